#pragma once

// Summary / report CSV (DESIGN.md): one row per trajectory, `profile,duration,` then per joint
// peak_v<i>,peak_a<i>,peak_j<i>,ratio_v<i>,ratio_a<i>,ratio_j<i>, then max_violation and jerk_integral<i>
// (integral of squared jerk).

#include <string>
#include <vector>

#include "trajan/core/trajectory_summary.h"

namespace trajan::io {

struct SummaryRow {
  std::string profile;
  TrajectorySummary summary;
};

std::string summary_csv(const std::vector<SummaryRow>& rows);

}  // namespace trajan::io
