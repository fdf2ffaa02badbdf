// libFuzzer target: the problem YAML reader, then, for the small joint problems it accepts, every profile's
// generator with its self-check (a wrong trajectory is a std::logic_error, a finding).

#include <variant>

#include "fuzz_input.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/profiles/profile_registry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return trajan::fuzz::run(data, size, [](const std::string& text) {
    const trajan::io::ProblemFile file = trajan::io::parse_problem(text, "fuzz.yaml");
    const auto* problem = std::get_if<trajan::Problem>(&file);
    if (problem == nullptr || problem->waypoints.size() > 8 || problem->num_joints() > 6) return;
    for (const trajan::ProfileInfo& info : trajan::joint_profiles()) {
      trajan::Problem p = *problem;
      p.profile = info.name;
      try {
        (void)trajan::generate(p);
      } catch (const trajan::InvalidInput&) {
      }
    }
  });
}
