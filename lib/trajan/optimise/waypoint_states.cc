#include "trajan/optimise/waypoint_states.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trajan::optimise {

int num_state_variables(const Problem& problem) {
  const int segments = static_cast<int>(problem.waypoints.size()) - 1;
  return segments + 2 * problem.num_joints() * (segments - 1);
}

MotionLimits joint_motion_limits(const Problem& problem, int joint) {
  return {problem.limits.velocity[joint], problem.limits.acceleration[joint], problem.limits.jerk[joint]};
}

double holdable_acceleration(const Problem& problem, int joint) {
  return std::min(problem.limits.acceleration[joint],
                  std::sqrt(2.0 * problem.limits.jerk[joint] * problem.limits.velocity[joint]));
}

Eigen::VectorXd pack_states(const Problem& problem, const WaypointStates& states) {
  const int n = problem.num_joints(), segments = static_cast<int>(problem.waypoints.size()) - 1;
  Eigen::VectorXd x(num_state_variables(problem));
  for (int k = 0; k < segments; ++k) x[k] = states.durations[static_cast<std::size_t>(k)];
  for (int w = 1; w < segments; ++w) {
    for (int i = 0; i < n; ++i) {
      x[via_state_index(segments, n, w, i)] = states.velocity(w, i);
      x[via_state_index(segments, n, w, i) + 1] = states.acceleration(w, i);
    }
  }
  return x;
}

WaypointStates unpack_states(const Problem& problem, const Eigen::VectorXd& x) {
  const int n = problem.num_joints(), segments = static_cast<int>(problem.waypoints.size()) - 1;
  WaypointStates s{std::vector<double>(x.data(), x.data() + segments), Eigen::MatrixXd(segments + 1, n),
                   Eigen::MatrixXd(segments + 1, n)};
  s.velocity.row(0) = problem.start_velocity().transpose();
  s.acceleration.row(0) = problem.start_acceleration().transpose();
  s.velocity.row(segments) = problem.goal_velocity().transpose();
  s.acceleration.row(segments) = problem.goal_acceleration().transpose();
  for (int w = 1; w < segments; ++w) {
    for (int i = 0; i < n; ++i) {
      s.velocity(w, i) = x[via_state_index(segments, n, w, i)];
      s.acceleration(w, i) = x[via_state_index(segments, n, w, i) + 1];
    }
  }
  return s;
}

namespace {

// The states along `seed` into `s`, or the index of the first waypoint it misses (-1 when none).
int states_at_breaks(const PiecewisePolynomial& seed, const Problem& problem, WaypointStates& s) {
  const int n = problem.num_joints();
  const int waypoints = static_cast<int>(problem.waypoints.size());
  s = {{}, Eigen::MatrixXd(waypoints, n), Eigen::MatrixXd(waypoints, n)};
  const std::vector<double>& breaks = seed.breaks();
  // The distance the motion travels between breaks: a long excursion meets its waypoints within 1e-8 of it, not
  // within 1e-9 of their own positions (the jerk-limited solver holds each segment's end to 1e-9 of its duration
  // times its peak speeds, up to three times the distance). Summed only where a strict match fails.
  const auto travel = [&] {
    double sum = 0.0;
    for (std::size_t m = 1; m < breaks.size(); ++m) {
      sum += (seed.value(breaks[m]) - seed.value(breaks[m - 1])).cwiseAbs().maxCoeff();
    }
    return sum;
  };
  std::size_t b = 0;
  double previous = seed.start_time();
  for (int k = 0; k < waypoints; ++k) {
    const Eigen::VectorXd& q = problem.waypoints[static_cast<std::size_t>(k)].q;
    // The goal is reached at the end (a trajectory may creep onto it within the tolerance before).
    if (k + 1 == waypoints) b = breaks.size() - 1;
    const auto first_within = [&](double tolerance) {
      std::size_t m = b;
      while (m < breaks.size() && (seed.value(breaks[m]) - q).cwiseAbs().maxCoeff() > tolerance) ++m;
      return m;
    };
    const std::size_t strict = first_within(kWaypointTolerance * std::max(1.0, q.cwiseAbs().maxCoeff()));
    b = strict < breaks.size() ? strict : first_within(1e-8 * std::max(1.0, travel()));
    if (b == breaks.size()) return k;
    const double t = breaks[b];
    if (k > 0) s.durations.push_back(t - previous);
    previous = t;
    // One-sided values from the segment that starts here (the last one at the end).
    const int segment = std::min(static_cast<int>(b), seed.num_segments() - 1);
    s.velocity.row(k) = seed.derivative_on_segment(segment, t, 1).transpose();
    s.acceleration.row(k) = seed.derivative_on_segment(segment, t, 2).transpose();
    if (k + 1 < waypoints) ++b;
  }
  return -1;
}

}  // namespace

WaypointStates states_along(const PiecewisePolynomial& seed, const Problem& problem) {
  WaypointStates s;
  if (const int missed = states_at_breaks(seed, problem, s); missed >= 0) {
    throw std::logic_error("the seed does not pass waypoints[" + std::to_string(missed) + "] at a break");
  }
  return s;
}

std::optional<WaypointStates> find_states_along(const PiecewisePolynomial& seed, const Problem& problem) {
  WaypointStates s;
  if (states_at_breaks(seed, problem, s) >= 0) return std::nullopt;
  return s;
}

}  // namespace trajan::optimise
