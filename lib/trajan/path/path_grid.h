#pragma once

// The path's quantities at the grid points of a parameterisation (time_optimal_parameterisation and the jerk-limited
// stage share one grid): q and its first three derivatives in s, the largest sdot^2 the velocity limits and the
// speed limit allow, and with a robot the torque in the path coordinates, tau = a(s) sddot + b(s) sdot^2 + c(s) +
// friction(q' sdot), with a = M q', b = M q'' + C(q, q') q', c = N + offset (Pham & Pham 2018, §3). Where the
// path's q' or q'' steps at a break (a line meeting an arc, a reversal), the trajectory's acceleration takes both
// sides' values as it passes: the grid point carries both, and a step in q' (a corner) is passed at rest.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"
#include "trajan/path/time_optimal_parameterisation.h"

namespace trajan {

struct GridPoint {
  double s = 0.0;
  int segment = 0;                  // of the path
  Eigen::VectorXd q, dq, ddq, dddq;  // q(s) and dq/ds, d2q/ds2, d3q/ds3
  Eigen::VectorXd a, b, c;          // with a robot only
  double x_velocity = INFINITY;     // sdot^2 at the velocity limit, min_i V_i^2 / q'_i^2, and the speed limit's;
                                    // 0 at a corner
  // At a break where q' or q'' steps: the ending segment's dq/ds, d2q/ds2 and (with a robot) a, b there. Empty
  // elsewhere.
  Eigen::VectorXd dq_before, ddq_before, a_before, b_before;
};

// Whether q' or q'' steps at the path's interior break k (1 <= k < num_segments) by more than rounding: relative to
// the larger side, and to |q'| / (the shorter adjacent segment) for q''.
bool path_steps_at(const PiecewisePolynomial& path, int k);

// Each path segment gets intervals in proportion to its length (at least one), so that no interval straddles a
// break of the path: options.grid_intervals in all, about.
std::vector<GridPoint> path_grid(const PiecewisePolynomial& path, const JointLimits& limits,
                                 const ParameterisationOptions& options);
// The grid at given s, ascending, which must hold every break of the path; a point on a break belongs to the
// segment that starts there.
std::vector<GridPoint> path_grid_at(const PiecewisePolynomial& path, const JointLimits& limits,
                                    const ParameterisationOptions& options, const std::vector<double>& s);

}  // namespace trajan
