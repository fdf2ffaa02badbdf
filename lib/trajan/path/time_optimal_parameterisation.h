#pragma once

// Time-optimal path parameterisation (issue 21): for a geometric path q(s), s in [0, S], the fastest s(t) under
// |qd_i| <= V_i, |qdd_i| <= A_i and, with a robot, |tau_i(q, qd, qdd)| <= tau_max_i (friction included), by
// reachability analysis (Pham & Pham 2018, "A new approach to time-optimal path parameterization based on
// reachability analysis", TOPP-RA). With x = sdot^2 and u = sddot, qd = q' sdot, qdd = q' u + q'' x, and
// tau = a(s) u + b(s) x + c(s) + friction(q' sdot) with a = M q', b = M q'' + C(q, q') q', c = N + offset, so every
// constraint is linear in (x, u) at each grid point s_i. With u constant on [s_i, s_{i+1}], x_{i+1} = x_i + 2 du.
// A backward pass computes the controllable sets K_i (the x_i from which the end is reachable), exactly, by
// projecting each grid point's polygon in (x, u) onto x; a forward pass then takes the largest u that stays in
// K_{i+1}. The result is optimal for the grid (every constraint collocated at the grid points); between them the
// limits hold only to the grid's resolution, which the caller checks on the written trajectory.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"
#include "trajan/optimise/nlp.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct ParameterisationOptions {
  int grid_intervals = 1000;    // over the whole path, each path segment getting at least one
  // The jerk-limited stage's grid (jerk_limited_parameterisation.h): uniform in TOPP-RA's time, with the path's
  // breaks added. Its NLP costs about 0.1 ms per interval and iteration.
  int jerk_grid_intervals = 100;
  const Robot* robot = nullptr;  // torque limits from robot->links[i].torque_limit when set
  double start_speed = 0.0, end_speed = 0.0;  // sdot at s = 0 and s = S
  // A bound on sdot along the path (e.g. a feed rate over |dx/ds|); none when empty. Enforced at the grid points.
  std::function<double(double s)> speed_limit;
  // Friction depends on sdot; it is evaluated at the previous pass's speeds until they change by less than this
  // (relative) or the pass count reaches max_friction_passes.
  double friction_tolerance = 1e-12;
  int max_friction_passes = 30;
};

// How the jerk-limited stage (jerk_limited_parameterisation.h) ended, where it ran.
struct JerkStage {
  bool ran = false;
  optimise::NlpResult solver;  // Ipopt's own status among it
  double seed_duration = 0.0;  // TOPP-RA's, without jerk limits [s]
  bool failed() const { return ran && solver.termination != Termination::kSuccess; }
};

struct TimeOptimalPath {
  PiecewisePolynomial trajectory;  // q(t) = q(s(t)), exact polynomials: s(t) is a polynomial on each grid interval
  PiecewisePolynomial timing;      // s(t): quadratic on each grid interval (TOPP-RA), cubic (the jerk-limited stage)
  std::vector<double> s, x;        // the grid and sdot^2 at its points
  std::vector<double> x_max;       // the largest controllable sdot^2 at each grid point (TOPP-RA's backward pass)
  int friction_passes = 1;
  // The uniform slow-down that made every limit hold between the grid points (path/uniform_slow_down.h): 1 as
  // time_optimal_parameterisation returns it, its factor after parameterise_path.
  double time_scale = 1.0;
  JerkStage jerk_stage;
  double duration() const { return trajectory.duration(); }
};

// Throws InvalidInput for bad options or limits, and when the path cannot be followed: the first grid point
// (from the end) whose controllable set is empty, with its s and the constraint that cannot hold there.
TimeOptimalPath time_optimal_parameterisation(const PiecewisePolynomial& path, const JointLimits& limits,
                                              const ParameterisationOptions& options = {});

}  // namespace trajan
