#include "trajan/profiles/time_allocation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {

std::vector<double> allocate_times(const Eigen::MatrixXd& q, const JointLimits& limits) {
  std::vector<double> times{0.0};
  for (int k = 0; k + 1 < q.rows(); ++k) {
    double duration = 0.0;
    for (int i = 0; i < q.cols(); ++i) {
      const double h = std::abs(q(k + 1, i) - q(k, i));
      duration = std::max({duration, h / limits.velocity[i], 2.0 * std::sqrt(h / limits.acceleration[i]),
                           4.0 * std::cbrt(h / (2.0 * limits.jerk[i]))});
    }
    if (!(duration > 0.0)) {
      std::ostringstream m;
      m << "cannot choose a time for the segment from waypoint " << k << " to " << k + 1
        << ": it does not move or no limit is finite; give the waypoints times (t)";
      throw InvalidInput(m.str());
    }
    times.push_back(times.back() + duration);
  }
  return times;
}

PiecewisePolynomial fit_to_limits(const PiecewisePolynomial& trajectory, const JointLimits& limits) {
  const std::vector<PeakValue> v = trajectory.peak_abs(1), a = trajectory.peak_abs(2), j = trajectory.peak_abs(3);
  double factor = 0.0;
  for (int i = 0; i < trajectory.num_joints(); ++i) {
    factor = std::max({factor, v[i].value / limits.velocity[i], std::sqrt(a[i].value / limits.acceleration[i]),
                       std::cbrt(j[i].value / limits.jerk[i])});
  }
  return factor > 0.0 ? trajectory.time_scaled(factor) : trajectory;
}

}  // namespace trajan
