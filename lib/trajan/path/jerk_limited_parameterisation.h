#pragma once

// The jerk-limited stage of path-min-time (issue 21, item 3; TOPP-RA and TOTG have none). On a grid uniform in
// the time of time_optimal_parameterisation's result, s(t) is a cubic on each grid interval (constant path jerk), twice continuously
// differentiable across the grid points, and the NLP
//
//   minimise sum_i h_i  over  sdot_i, sddot_i at the grid points and the interval durations h_i
//   s.t.  s_{i+1} - s_i = sdot_i h + sddot_i h^2 / 3 + sddot_{i+1} h^2 / 6,  sdot_{i+1} - sdot_i = (sddot_i + sddot_{i+1}) h / 2
//         |q' sdot| <= V, |q' sddot + q'' sdot^2| <= A, |a sddot + b sdot^2 + c + friction| <= tau_max at every grid point
//         |q' sdddot + 3 q'' sdot sddot + q''' sdot^3| <= J at both ends of every interval (the joint jerk of q(s(t)))
//         0 <= sdot <= the velocity and speed limits' bound at every interval's midpoint too
//
// is solved by Ipopt from TOPP-RA's profile (exact Jacobian and Hessian), from rest to rest (sdot = sddot = 0 at
// both ends). Its limits are collocated at the grid points; a uniform slow-down (uniform_slow_down.h) then makes
// every limit hold on the written trajectory.

#include "trajan/optimise/nlp.h"
#include "trajan/path/time_optimal_parameterisation.h"

namespace trajan {

// fastest: TOPP-RA's result (time_optimal_parameterisation) on the same path, limits and options. The stage's grid
// has options.jerk_grid_intervals intervals uniform in its time, plus the path's breaks. Throws InvalidInput for
// nonzero end speeds (the stage starts and ends at rest) and for a path whose q' or q'' steps at a break (the
// joint jerk would be infinite there at any speed but zero). Non-convergence is not an exception:
// result.jerk_stage.solver says how Ipopt ended. The result's s and x are on the stage's grid; x_max is empty.
TimeOptimalPath jerk_limited_parameterisation(const PiecewisePolynomial& path, const JointLimits& limits,
                                              const ParameterisationOptions& options, const TimeOptimalPath& fastest,
                                              const optimise::NlpOptions& nlp = {});

// TOPP-RA, then, where some joint has a finite jerk limit, the jerk-limited stage from its result; either slowed down
// uniformly until every limit holds on the written trajectory (uniform_slow_down.h).
TimeOptimalPath parameterise_path(const PiecewisePolynomial& path, const JointLimits& limits,
                                  const ParameterisationOptions& options, const optimise::NlpOptions& nlp = {});

}  // namespace trajan
