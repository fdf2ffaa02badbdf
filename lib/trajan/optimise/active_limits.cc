#include "trajan/optimise/active_limits.h"

#include "trajan/optimise/via_state_search.h"
#include "trajan/optimise/waypoint_states.h"

namespace trajan::optimise {
namespace {

constexpr double kReached = 1.0 - 1e-6;  // a peak this close to its limit counts as reaching it

// The pieces of t between the breaks at times `from` and `to` (waypoints sit on breaks).
PiecewisePolynomial slice(const PiecewisePolynomial& t, double from, double to) {
  std::vector<double> breaks;
  std::vector<double> coefficients;
  const int order = t.degree() + 1;
  for (int s = 0; s < t.num_segments(); ++s) {
    const double begin = t.breaks()[static_cast<std::size_t>(s)], end = t.breaks()[static_cast<std::size_t>(s) + 1];
    if (begin < from - 1e-12 * std::max(1.0, from) || end > to + 1e-12 * std::max(1.0, to)) continue;
    if (breaks.empty()) breaks.push_back(begin);
    breaks.push_back(end);
    for (int i = 0; i < t.num_joints(); ++i) {
      const std::span<const double> c = t.coefficients(s, i);
      coefficients.insert(coefficients.end(), c.begin(), c.begin() + order);
    }
  }
  return PiecewisePolynomial(std::move(breaks), t.num_joints(), t.degree(), std::move(coefficients));
}

}  // namespace

std::vector<SegmentLimits> active_limits(const PiecewisePolynomial& trajectory, const Problem& problem) {
  const WaypointStates states = states_along(trajectory, problem);
  const Eigen::MatrixXd own = joint_least_durations(problem, states);
  std::vector<SegmentLimits> out;
  double start = trajectory.start_time();
  for (std::size_t k = 0; k < states.durations.size(); ++k) {
    const double end = start + states.durations[k];
    const PiecewisePolynomial piece = slice(trajectory, start, end);
    SegmentLimits s{states.durations[k], 0, {}};
    own.row(static_cast<Eigen::Index>(k)).maxCoeff(&s.slowest_joint);
    const std::vector<PeakValue> v = piece.peak_abs(1), a = piece.peak_abs(2), j = piece.peak_abs(3);
    for (int i = 0; i < problem.num_joints(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      s.reached.push_back({v[u].value >= kReached * problem.limits.velocity[i],
                           a[u].value >= kReached * problem.limits.acceleration[i],
                           j[u].value >= kReached * problem.limits.jerk[i]});
    }
    out.push_back(std::move(s));
    start = end;
  }
  return out;
}

}  // namespace trajan::optimise
