#pragma once

// A geometric path in joint space through waypoints (issue 21): q(s) for s in [0, S], the quintic spline (continuous
// to the fourth derivative, so q', q'', q''' are continuous for the jerk of a parameterisation) with knots at the
// cumulative chord lengths |q_k - q_{k-1}|, leaving the ends along the first and last chords at unit speed
// (|q'| = 1 there) with q'' = 0. s is then close to the joint-space arc length.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// The path's first and second derivatives with respect to s at its ends (unit speed: |q'| = 1), e.g. the tangent and
// curvature of the arc a task-space path starts or ends on.
struct PathEnds {
  Eigen::VectorXd start_tangent, start_curvature, end_tangent, end_curvature;
};

// Throws InvalidInput for fewer than two waypoints, waypoints of different sizes, or two consecutive equal ones
// (naming the index). Without `ends`, along the first and last chords with q'' = 0.
PiecewisePolynomial joint_path(const std::vector<Eigen::VectorXd>& waypoints, const PathEnds* ends = nullptr);

}  // namespace trajan
