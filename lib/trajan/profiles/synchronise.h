#pragma once

// Time synchronisation of joints: all joints of a point-to-point move start and finish together.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// One joint's rest-to-rest profile from q0 to q1 (q0 != q1), starting at t = 0.
using SingleJointProfile = std::function<PiecewisePolynomial(int joint, double q0, double q1)>;

// Each joint moves by its own profile, stretched by time scaling (t -> lambda t, lambda >= 1) to the duration of the
// slowest joint, or to `duration` if that is longer. Stretching a rest-to-rest profile keeps its boundary conditions
// and divides its velocities, accelerations and jerks by lambda, lambda^2, lambda^3, so every joint stays within its
// own limits. Joints that do not move hold their position. Throws InvalidInput when no joint moves, or (naming the
// joint) when a joint's profile fails.
PiecewisePolynomial synchronised_move(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                      const SingleJointProfile& profile, double duration = 0.0);

// Synchronised moves from each waypoint (rows of q) to the next, stopping at every via point. With times, waypoint k
// is reached exactly at times[k] (a time earlier than the profile allows is an error naming the waypoint);
// without, each move takes its minimum synchronised time from t = 0. Waypoints equal to the previous one are passed
// over when there are no times.
PiecewisePolynomial stop_at_every_waypoint(const Eigen::MatrixXd& q, const SingleJointProfile& profile,
                                           const std::optional<std::vector<double>>& times);

}  // namespace trajan
