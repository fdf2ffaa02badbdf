// libFuzzer target: the G-code reader.

#include "fuzz_input.h"
#include "trajan/io/gcode.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return trajan::fuzz::run(data, size, [](const std::string& text) { (void)trajan::io::parse_gcode(text, "fuzz.nc"); });
}
