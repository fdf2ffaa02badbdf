#include "trajan/core/trajectory_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajan {
namespace {

Eigen::VectorXd to_vector(const std::vector<PeakValue>& peaks) {
  Eigen::VectorXd v(static_cast<int>(peaks.size()));
  for (std::size_t i = 0; i < peaks.size(); ++i) v[static_cast<int>(i)] = peaks[i].value;
  return v;
}

Eigen::VectorXd ratio(const Eigen::VectorXd& peak, const Eigen::VectorXd& limit) {
  Eigen::VectorXd r(peak.size());
  for (int i = 0; i < peak.size(); ++i) r[i] = std::isinf(limit[i]) ? 0.0 : peak[i] / limit[i];
  return r;
}

}  // namespace

TrajectorySummary summarise(const PiecewisePolynomial& trajectory, const JointLimits& limits,
                            const Eigen::VectorXd& start_acceleration, const Eigen::VectorXd& goal_acceleration) {
  TrajectorySummary s;
  s.duration = trajectory.duration();
  s.peak_velocity = to_vector(trajectory.peak_abs(1));
  s.peak_acceleration = to_vector(trajectory.peak_abs(2));
  s.peak_jerk = to_vector(trajectory.peak_abs(3));

  const std::vector<double> squared_acceleration = trajectory.integral_of_squared(2);
  s.rms_acceleration = (Eigen::Map<const Eigen::VectorXd>(squared_acceleration.data(), trajectory.num_joints()) /
                        s.duration).cwiseSqrt();
  const std::vector<double> squared_jerk = trajectory.integral_of_squared(3);
  s.jerk_integral = Eigen::Map<const Eigen::VectorXd>(squared_jerk.data(), trajectory.num_joints());
  const std::vector<double> interior_steps = trajectory.max_jump(2);
  const Eigen::VectorXd first = trajectory.derivative_on_segment(0, trajectory.start_time(), 2);
  const Eigen::VectorXd last = trajectory.derivative_on_segment(trajectory.num_segments() - 1,
                                                                trajectory.end_time(), 2);
  // A step within the jerk times the rounding of the break times is none (a 1e4 s motion under J = 775,
  // A = 0.0087 steps by 3e-9 at its breaks).
  const double time_rounding = trajectory.break_rounding();
  for (int i = 0; i < trajectory.num_joints(); ++i) {
    const double step = std::max({interior_steps[i], std::abs(first[i] - start_acceleration[i]),
                                  std::abs(last[i] - goal_acceleration[i])});
    if (step > kContinuityTolerance * std::max(1.0, s.peak_acceleration[i]) + time_rounding * s.peak_jerk[i]) {
      s.peak_jerk[i] = std::numeric_limits<double>::infinity();
      s.jerk_integral[i] = std::numeric_limits<double>::infinity();
    }
  }

  set_limit_ratios(s, limits);
  return s;
}

void set_limit_ratios(TrajectorySummary& s, const JointLimits& limits) {
  s.ratio_velocity = ratio(s.peak_velocity, limits.velocity);
  s.ratio_acceleration = ratio(s.peak_acceleration, limits.acceleration);
  s.ratio_jerk = ratio(s.peak_jerk, limits.jerk);
  const double worst = std::max({s.ratio_velocity.maxCoeff(), s.ratio_acceleration.maxCoeff(),
                                 s.ratio_jerk.maxCoeff()});
  s.max_violation = std::max(0.0, worst - 1.0);
}

}  // namespace trajan
