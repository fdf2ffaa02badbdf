#pragma once

// A geometric path in joint space through waypoints (issue 21): q(s) for s in [0, S], the quintic spline (continuous
// to the fourth derivative, so q', q'', q''' are continuous for the jerk of a parameterisation) with knots at the
// cumulative chord lengths |q_k - q_{k-1}|, leaving the ends along the first and last chords at unit speed
// (|q'| = 1 there) with q'' = 0. s is then close to the joint-space arc length.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Throws InvalidInput for fewer than two waypoints, waypoints of different sizes, or two consecutive equal ones
// (naming the index).
PiecewisePolynomial joint_path(const std::vector<Eigen::VectorXd>& waypoints);

}  // namespace trajan
