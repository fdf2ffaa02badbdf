#pragma once

// Every input file is read through here, so that a device, a directory or an absurdly large file is refused with a
// message before memory is allocated for it (issue 8).

#include <cstdint>
#include <string>

namespace trajan::io {

// Input size limits [bytes]: far above any real file of the kind, far below what would exhaust memory.
constexpr std::uintmax_t kMaxDescriptionBytes = std::uintmax_t{64} << 20;  // YAML, URDF, manifests, G-code
constexpr std::uintmax_t kMaxDataBytes = std::uintmax_t{2} << 30;          // logs and trajectory CSVs

// The whole file as text. Throws InvalidInput "PATH: cannot open WHAT" when it does not exist or cannot be read,
// "PATH: WHAT is not a regular file" for devices, pipes and directories, and "PATH: WHAT has N bytes, more than the
// M trajan reads" beyond max_bytes.
std::string read_text_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes);

}  // namespace trajan::io
