// libFuzzer target: the URDF reader (urdfdom's parser, then trajan's chain extraction and its trajan:drive
// extension), and for every file it accepts the writer of identified robots: the written URDF must read back as
// the same robot (a writer that lost or bent a value is a finding).

#include <stdexcept>

#include "fuzz_input.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/io/robot_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return trajan::fuzz::run(data, size, [](const std::string& text) {
    const trajan::Robot robot = trajan::io::parse_robot_urdf(text, "fuzz.urdf");
    const trajan::Robot back = trajan::io::parse_robot_urdf(trajan::io::robot_urdf(robot, text, "fuzz.urdf"), "written.urdf");
    const Eigen::VectorXd a = trajan::parameter_vector(robot), b = trajan::parameter_vector(back);
    if (a.size() != b.size() || ((a - b).array().abs() > 1e-9 * (1.0 + a.array().abs())).any()) {
      throw std::logic_error("the written URDF does not read back as the robot");
    }
  });
}
