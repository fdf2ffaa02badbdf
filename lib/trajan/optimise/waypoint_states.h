#pragma once

// The shared vocabulary of the via-point transcriptions: the trajectory is fixed at the waypoints' positions and
// described by the segment durations T_k and the velocity and acceleration at every waypoint (the start's and
// goal's given, the via points' free unless the problem gives them).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/joint_motion.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

struct WaypointStates {
  std::vector<double> durations;  // T_k of segment k (waypoint k to k + 1) [s]
  Eigen::MatrixXd velocity;       // (waypoints x joints) [/s]
  Eigen::MatrixXd acceleration;   // (waypoints x joints) [/s^2]
};

// The NLP variables of the via-point transcriptions: T_0 .. T_{K-1}, then for every via point w = 1 .. K-1 and
// joint i the pair (v, a) at index via_state_index(K, n, w, i) and the one after it.
inline int via_state_index(int segments, int joints, int waypoint, int joint) {
  return segments + ((waypoint - 1) * joints + joint) * 2;
}
int num_state_variables(const Problem& problem);
// Joint i's velocity, acceleration and jerk limits as the jerk-limited solver takes them.
MotionLimits joint_motion_limits(const Problem& problem, int joint);
// The largest |a| of any via state joint i can pass within its limits, min(A, sqrt(2 J V)): the velocity the
// acceleration adds while it ramps to zero after the via point, and the one it was reached from before it, stay
// within the limit, |v +- a|a| / (2J)| <= V, i.e. |v| + a^2 / (2J) <= V. Under jerk limits far below the
// accelerations (ramps A / J longer than the motion) it is a small part of A.
double holdable_acceleration(const Problem& problem, int joint);
Eigen::VectorXd pack_states(const Problem& problem, const WaypointStates& states);
// The variables as states; the start's and goal's come from the problem (default rest).
WaypointStates unpack_states(const Problem& problem, const Eigen::VectorXd& x);

// A trajectory passes a waypoint where every joint is within this of its position, relative to max(1, the largest
// |q| of the waypoint).
constexpr double kWaypointTolerance = 1e-9;

// The times, velocities and accelerations of `seed` where it passes the problem's waypoints, which it must reach at
// breaks in order (every generator with passes_via_points does): each via point at the first break after the previous
// one where all joints are within kWaypointTolerance of it, or where none is, within 1e-8 of the distance travelled
// between breaks (a long excursion's positions are integrated on that scale); the goal at the end. Throws
// std::logic_error when the seed misses one; find_states_along returns std::nullopt then.
WaypointStates states_along(const PiecewisePolynomial& seed, const Problem& problem);
std::optional<WaypointStates> find_states_along(const PiecewisePolynomial& seed, const Problem& problem);

}  // namespace trajan::optimise
