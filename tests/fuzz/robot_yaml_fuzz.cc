// libFuzzer target: the robot YAML reader (DH links, inertial parameters, friction, motors).

#include "fuzz_input.h"
#include "trajan/io/robot_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return trajan::fuzz::run(data, size, [](const std::string& text) { (void)trajan::io::parse_robot_yaml(text, "fuzz.yaml"); });
}
