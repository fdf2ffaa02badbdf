#include "trajan/io/summary_csv.h"

#include "trajan/io/trajectory_csv.h"

namespace trajan::io {

std::string summary_csv(const std::vector<SummaryRow>& rows) {
  const int joints = rows.empty() ? 0 : static_cast<int>(rows.front().summary.peak_velocity.size());
  std::string out = "profile,duration";
  for (int i = 1; i <= joints; ++i) {
    for (const char* column : {"peak_v", "peak_a", "peak_j", "ratio_v", "ratio_a", "ratio_j"}) {
      out += "," + std::string(column) + std::to_string(i);
    }
  }
  out += ",max_violation";
  for (int i = 1; i <= joints; ++i) out += ",jerk_integral" + std::to_string(i);
  out += '\n';
  for (const SummaryRow& row : rows) {
    const TrajectorySummary& s = row.summary;
    out += row.profile + "," + format_number(s.duration);
    for (int i = 0; i < joints; ++i) {
      for (double x : {s.peak_velocity[i], s.peak_acceleration[i], s.peak_jerk[i], s.ratio_velocity[i],
                       s.ratio_acceleration[i], s.ratio_jerk[i]}) {
        out += "," + format_number(x);
      }
    }
    out += "," + format_number(s.max_violation);
    for (int i = 0; i < joints; ++i) out += "," + format_number(s.jerk_integral[i]);
    out += '\n';
  }
  return out;
}

}  // namespace trajan::io
