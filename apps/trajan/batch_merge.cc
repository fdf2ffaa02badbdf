#include "batch_merge.h"

#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "batch_rows.h"
#include "exit_codes.h"
#include "trajan/core/error.h"
#include "trajan/io/atomic_file.h"

namespace trajan::cli {

namespace fs = std::filesystem;

int merge_shards(const std::vector<io::BatchEntry>& entries, const fs::path& out) {
  // The shard files present, by their count N and index I.
  std::map<int, std::map<int, fs::path>> by_count;
  const std::regex name(R"(summary-(\d{1,6})-of-(\d{1,6})\.csv)");
  std::error_code error;
  for (const fs::directory_entry& f : fs::directory_iterator(out, error)) {
    std::smatch m;
    const std::string file = f.path().filename().string();
    if (std::regex_match(file, m, name)) by_count[std::stoi(m[2])][std::stoi(m[1])] = f.path();
  }
  if (error) throw InvalidInput(out.string() + ": cannot read the folder: " + error.message());
  if (by_count.empty()) throw InvalidInput(out.string() + ": no shard summaries (summary-I-of-N.csv) to merge");
  if (by_count.size() > 1) {
    std::ostringstream m;
    m << out.string() << ": shard summaries of more than one run (";
    for (auto it = by_count.begin(); it != by_count.end(); ++it) m << (it == by_count.begin() ? "" : ", ") << "of-" << it->first;
    m << "): remove the other run's files or merge in separate folders";
    throw InvalidInput(m.str());
  }
  const int count = by_count.begin()->first;
  const std::map<int, fs::path>& shards = by_count.begin()->second;
  for (int i = 0; i < count; ++i) {
    if (!shards.count(i)) {
      throw InvalidInput(out.string() + ": incomplete: " + shard_summary_name(i, count) + " is missing (shard " +
                         std::to_string(i) + " of " + std::to_string(count) + " has not finished)");
    }
  }
  if (shards.rbegin()->first >= count) {
    throw InvalidInput(shards.rbegin()->second.string() + ": shard index beyond its count");
  }

  std::vector<std::optional<std::string>> rows(entries.size());
  for (const auto& [shard, path] : shards) {
    std::ifstream in(path);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.empty() || line + "\n" == kBatchSummaryHeader) continue;
      const std::string where = path.string() + ":" + std::to_string(number);
      std::size_t index = 0;
      try {
        index = std::stoul(line);
      } catch (const std::exception&) {
        throw InvalidInput(where + ": not a batch summary row: " + line);
      }
      if (index >= entries.size()) {
        throw InvalidInput(where + ": row " + std::to_string(index) + " is beyond the manifest's " +
                           std::to_string(entries.size()) + " problems: not this run's");
      }
      const io::BatchEntry& e = entries[index];
      if (line.rfind(batch_row_key(static_cast<int>(index), e), 0) != 0) {
        throw InvalidInput(where + ": row " + std::to_string(index) + " is not the manifest's problem " +
                           std::to_string(index) + " (" + e.problem + ", " + e.command + "): not this run's");
      }
      if (static_cast<int>(index % static_cast<std::size_t>(count)) != shard) {
        throw InvalidInput(where + ": problem " + std::to_string(index) + " belongs to shard " +
                           std::to_string(index % static_cast<std::size_t>(count)) + ", not " + std::to_string(shard));
      }
      if (rows[index]) throw InvalidInput(where + ": problem " + std::to_string(index) + " appears twice");
      rows[index] = line + "\n";
    }
  }
  std::string csv = kBatchSummaryHeader;
  int failures = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (!rows[k]) {
      throw InvalidInput(out.string() + ": incomplete: no row for problem " + std::to_string(k) + " (" +
                         entries[k].problem + ") in " + shard_summary_name(static_cast<int>(k) % count, count));
    }
    csv += *rows[k];
    if (batch_row_failed(*rows[k])) ++failures;
  }
  io::AtomicOutputs outputs;
  outputs.add(out / "summary.csv", csv);
  outputs.commit();
  std::cout << "batch: " << count << " shards merged, " << rows.size() << " problems (" << failures
            << " failed), summary " << (out / "summary.csv").string() << "\n";
  return failures == 0 ? kSuccess : kFailure;
}

}  // namespace trajan::cli
