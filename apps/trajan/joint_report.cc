#include "joint_report.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace trajan::cli {
namespace {

// The peak as a percentage of its limit; "-" where there is no limit.
std::string percent(double ratio, double limit = 1.0) {
  std::ostringstream s;
  if (std::isinf(limit)) return "-";
  if (std::isinf(ratio)) return "inf";
  s << std::fixed << std::setprecision(1) << 100.0 * ratio << "%";
  return s.str();
}

std::string quantity(double x) {
  if (std::isinf(x)) return "inf";
  std::ostringstream s;
  s << std::setprecision(6) << x;
  return s.str();
}

}  // namespace

void print_joint_summary(const Problem& p, const TrajectorySummary& s, std::size_t samples, bool task_space) {
  const double scale = p.units == "deg" ? 180.0 / M_PI : 1.0;
  std::cout << "problem " << (p.name.empty() ? "(unnamed)" : p.name) << ", profile " << p.profile << ", "
            << p.num_joints() << (task_space ? " axes, " : " joints, ") << p.waypoints.size() << " waypoints\n";
  std::cout << "duration " << std::setprecision(9) << s.duration << " s, " << samples << " samples at "
            << p.sample_rate << " Hz\n";
  if (task_space) {
    std::cout << "peaks in the waypoints' units per s, s^2, s^3";
  } else {
    std::cout << "peaks in " << p.units << "/s, " << p.units << "/s^2, " << p.units << "/s^3";
  }
  std::cout << " and as % of the limit (jerk inf: the acceleration steps)\n";
  std::cout << std::left << std::setw(7) << (task_space ? "axis" : "joint") << std::right << std::setw(12) << "|v|" << std::setw(9) << "v%"
            << std::setw(12) << "|a|" << std::setw(9) << "a%" << std::setw(12) << "|j|" << std::setw(9) << "j%"
            << "\n";
  for (int i = 0; i < p.num_joints(); ++i) {
    std::cout << std::left << std::setw(7) << i + 1 << std::right << std::setw(12)
              << quantity(scale * s.peak_velocity[i]) << std::setw(9) << percent(s.ratio_velocity[i], p.limits.velocity[i]) << std::setw(12)
              << quantity(scale * s.peak_acceleration[i]) << std::setw(9) << percent(s.ratio_acceleration[i], p.limits.acceleration[i])
              << std::setw(12) << quantity(scale * s.peak_jerk[i]) << std::setw(9) << percent(s.ratio_jerk[i], p.limits.jerk[i])
              << "\n";
  }
  if (s.max_violation > 1e-9) {
    std::cout << "LIMITS EXCEEDED: worst by " << percent(s.max_violation) << "\n";
  } else {
    std::cout << "within every limit\n";
  }
}

}  // namespace trajan::cli
