#include "trajan/io/manifest.h"

#include <glob.h>

#include <filesystem>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/text_file.h"

namespace trajan::io {
namespace {

namespace fs = std::filesystem;

bool is_reserved(const std::string& word) {
  return word == "--output" || word == "-o" || word == "--summary" || word == "-s" || word == "--quiet" ||
         word == "-q" || word.rfind("--output=", 0) == 0 || word.rfind("--summary=", 0) == 0;
}

}  // namespace

std::vector<BatchEntry> parse_manifest(const std::string& text, const std::string& source,
                                       const std::string& base_directory) {
  std::vector<BatchEntry> entries;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    const auto fail = [&](const std::string& why) {
      throw InvalidInput(source + ":" + std::to_string(number) + ": " + why);
    };
    BatchEntry e;
    e.line = number;
    const fs::path path = w[0];
    e.problem = path.is_absolute() ? path.string() : (fs::path(base_directory) / path).lexically_normal().string();
    if (w.size() > 1) {
      e.command = w[1] == "optimize" ? "optimise" : w[1];
      if (e.command != "generate" && e.command != "optimise") {
        fail("subcommand '" + w[1] + "' cannot run in a batch (generate or optimise)");
      }
    }
    for (std::size_t k = 2; k < w.size(); ++k) {
      if (is_reserved(w[k])) fail("option '" + w[k] + "' is set by the batch itself (outputs go to --out)");
      e.options.push_back(w[k]);
    }
    entries.push_back(std::move(e));
  }
  if (entries.empty()) throw InvalidInput(source + ": the manifest lists no problem");
  return entries;
}

std::vector<BatchEntry> load_batch(const std::string& manifest_or_glob) {
  const std::string& arg = manifest_or_glob;
  if (arg.find_first_of("*?[") != std::string::npos) {
    glob_t matches{};
    const int status = glob(arg.c_str(), 0, nullptr, &matches);
    std::vector<BatchEntry> entries;
    for (std::size_t k = 0; status == 0 && k < matches.gl_pathc; ++k) entries.push_back({matches.gl_pathv[k], "generate", {}, 0});
    globfree(&matches);
    if (entries.empty()) throw InvalidInput("'" + arg + "' matches no file");
    return entries;  // glob sorts its matches
  }
  const fs::path path = arg;
  if (path.extension() == ".yaml" || path.extension() == ".yml") return {{arg, "generate", {}, 0}};
  return parse_manifest(read_text_file(arg, "the manifest", kMaxDescriptionBytes), arg, path.parent_path().string());
}

}  // namespace trajan::io
