#include "trajan/io/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan::io {

std::string read_text_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status)) throw InvalidInput(path + ": cannot open " + what);
  if (!fs::is_regular_file(status)) throw InvalidInput(path + ": " + what + " is not a regular file");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw InvalidInput(path + ": cannot open " + what);
  if (size > max_bytes) {
    std::ostringstream m;
    m << path << ": " << what << " has " << size << " bytes, more than the " << max_bytes << " trajan reads";
    throw InvalidInput(m.str());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot open " + what);
  std::string text(size, '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) throw InvalidInput(path + ": cannot read " + what);
  return text;
}

}  // namespace trajan::io
