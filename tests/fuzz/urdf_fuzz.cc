// libFuzzer target: the URDF reader (urdfdom's parser, then trajan's chain extraction).

#include "fuzz_input.h"
#include "trajan/io/robot_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return trajan::fuzz::run(data, size, [](const std::string& text) { (void)trajan::io::parse_robot_urdf(text, "fuzz.urdf"); });
}
