// libFuzzer target: the CSV reader and what reads its tables: logs and trajectories (t, q, qd, qdd, tau) with their
// interpolation, and teach-pendant waypoints.

#include "fuzz_input.h"
#include "trajan/io/log_csv.h"
#include "trajan/io/trajectory_csv.h"
#include "trajan/io/waypoint_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return trajan::fuzz::run(data, size, [](const std::string& text) {
    const trajan::io::CsvTable table = trajan::io::parse_csv(text, "fuzz.csv");
    try {
      (void)trajan::io::waypoints_from_csv(table, 1.0);
    } catch (const trajan::InvalidInput&) {
    }
    const trajan::io::JointSamples samples = trajan::io::read_joint_samples(table, true, false);
    (void)trajan::io::interpolate_samples(samples);
  });
}
