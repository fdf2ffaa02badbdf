#pragma once

// What every libFuzzer target shares: the input as text, and the rule that trajan::InvalidInput is a reader's
// proper answer to bad input. Anything else that escapes (std::logic_error from a self-check, a std::bad_alloc, an
// exception of a library the reader should have translated), and every crash, hang or sanitizer report, is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "trajan/core/error.h"

namespace trajan::fuzz {

template <typename Read>
int run(const std::uint8_t* data, std::size_t size, Read read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const InvalidInput&) {
  }
  return 0;
}

}  // namespace trajan::fuzz
