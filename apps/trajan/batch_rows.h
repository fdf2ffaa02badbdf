#pragma once

// The batch summary's rows (DESIGN.md's batch summary CSV), shared by the batch and the merge of its shards.

#include <string>

#include "trajan/io/manifest.h"

namespace trajan::cli {

inline constexpr const char* kBatchSummaryHeader =
    "index,problem,command,status,exit_code,profile,duration,max_violation,worst_ratio_v,worst_ratio_a,"
    "worst_ratio_j,message\n";

// What a row begins with when it is the result of manifest entry `index`: its index, problem and command.
inline std::string batch_row_key(int index, const io::BatchEntry& e) {
  return std::to_string(index) + "," + e.problem + "," + e.command + ",";
}

// Unless the status column (the fourth) says "ok": an error row, or a row too short.
inline bool batch_row_failed(const std::string& row) {
  std::size_t at = 0;
  for (int column = 0; column < 3; ++column) {
    at = row.find(',', at);
    if (at == std::string::npos) return true;
    ++at;
  }
  return row.compare(at, 3, "ok,") != 0;
}

// The summary file of shard I of N.
inline std::string shard_summary_name(int index, int count) {
  return "summary-" + std::to_string(index) + "-of-" + std::to_string(count) + ".csv";
}

}  // namespace trajan::cli
