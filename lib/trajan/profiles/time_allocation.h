#pragma once

// Times for interpolating profiles (splines) when a problem gives waypoints without times.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Waypoint times from t = 0: each segment lasts as long as the slowest joint's lower bound from its limits taken one
// at a time, max(|h| / vmax, 2 sqrt(|h| / amax), 4 cbrt(|h| / (2 jmax))). Only the ratios matter when the result is
// passed to fit_to_limits. Throws InvalidInput when a segment does not move or every limit is infinite.
std::vector<double> allocate_times(const Eigen::MatrixXd& q, const JointLimits& limits);

// The trajectory uniformly time-scaled so that its tightest limit holds with equality: the factor is the largest of
// peak|v| / vmax, sqrt(peak|a| / amax), cbrt(peak|j| / jmax) over joints (jerk within segments). Valid for
// trajectories that start and end at rest, which time scaling keeps at rest.
PiecewisePolynomial fit_to_limits(const PiecewisePolynomial& trajectory, const JointLimits& limits);

}  // namespace trajan
