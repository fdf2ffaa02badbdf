#pragma once

// An upper bound on the minimum time through the waypoints, written apart from the optimiser (issue 14): a direct
// transcription with piecewise-constant jerk on a uniform grid of N steps per segment,
//
//   minimise sum_k T_k  over T_k, every node's (q, v, a) and every step's jerk j, with h_k = T_k / N:
//     q' = q + h v + h^2 a / 2 + h^3 j / 6,   v' = v + h a + h^2 j / 2,   a' = a + h j    (exact integration)
//     |j| <= J, |a| <= A at the nodes (a is piecewise linear: exact), |v| <= V at the nodes and
//     |v_m + a_m h_k / 2| <= V for every step m,
//     positions at the waypoint nodes, boundary (and given via) states.
//
// Within a step the velocity is quadratic; an interior extremum lies where the acceleration, linear from a_m, reaches
// zero at some 0 < t* < h, and is v_m + a_m t* / 2, between v_m and v_m + a_m h / 2. So every feasible point of the
// grid problem is a trajectory within the limits: the grid optimum is an upper bound on the true minimum time. It
// loses at most J h^2 / 8 of velocity at an extremum inside a step, none at a cruise on the limit, and approaches
// the minimum as N grows (the switching instants are then resolved ever finer). For fixed T_k the problem is a linear
// program; with T_k free Ipopt solves it with the exact Hessian, by default from the stopping seed (every segment's
// jerk-limited moves stopping at each waypoint), so it shares nothing with the optimiser's search. Its trajectory is
// checked at exact extrema before the bound is reported.

#include <memory>
#include <string>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/optimise/nlp.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

constexpr int kDefaultGridSteps = 100;  // per segment

// The steps per segment that make a step no longer than the shortest jerk ramp of any joint, A_i / J_i, at a longest
// segment of `longest_segment` [s]. A grid that does not resolve the ramps lies well above the minimum: under the
// Panda's published limits (ramps of 2 ms in half-second segments) 100 steps lie 0.32 % above the optimum, 200
// 0.068 %, 300 0.016 %; the solve grows faster than the steps (three via points: 28 s for --verify's two grids at
// 200 steps, minutes at 391).
int ramp_resolving_steps(const Problem& problem, double longest_segment);

// The grid's objective: w_t sum_k T_k + w_j sum_i integral (j_i / J_i)^2 dt (the time-jerk objective of
// smooth_transcription.h; the bound is w_t = 1, w_j = 0).
struct GridObjective {
  double weight_time = 1.0;
  double weight_jerk = 0.0;
};

struct GridBound {
  double duration;                        // sum T_k of the grid optimum [s]
  WaypointStates states;                  // segment durations, velocities and accelerations at the waypoints
  PiecewisePolynomial trajectory;         // the grid optimum, piecewise cubic
  NlpResult solver;
  // The trajectory keeps every limit at its exact extrema (within 1e-8 relative), passes every waypoint at its node
  // as the optimiser's verification reads it (waypoint_states.h) and meets the boundary states: only then is
  // `duration` an upper bound on the minimum time.
  bool feasible;
  std::string infeasibility;  // why not, when !feasible
};

// Throws InvalidInput for problems min-time refuses (check_jerk_limited_problem) and for steps_per_segment < 1.
GridBound grid_bound(const Problem& problem, int steps_per_segment, const NlpOptions& options);
// The same started from `start` (sampled at the grid's nodes), which must pass the waypoints at breaks: from an
// optimiser's result, a grid optimum below it shows a descent the optimiser missed.
GridBound grid_bound(const Problem& problem, int steps_per_segment, const NlpOptions& options,
                     const PiecewisePolynomial& start);
// The same grid under any GridObjective. With a jerk weight it is a time-jerk transcription whose piecewise-constant
// jerk can hold a minimum-time optimum's bang-bang structure, which one quintic per segment cannot: as w_j -> 0 its
// optimum approaches the grid bound, and so the minimum time (issue 14).
GridBound grid_optimum(const Problem& problem, int steps_per_segment, const NlpOptions& options,
                       const PiecewisePolynomial& start, const GridObjective& objective);
// The lower of two bounds of the same problem: `first` where it is feasible and no longer than `second` (or `second`
// is not feasible), else `second`. `trajan optimise --verify` takes it of the grids from the seed and the optimum.
const GridBound& better_bound(const GridBound& first, const GridBound& second);
// The grid's NLP itself (for its derivative tests).
std::unique_ptr<Nlp> grid_nlp(const Problem& problem, int steps_per_segment, const PiecewisePolynomial& start,
                              const GridObjective& objective);

}  // namespace trajan::optimise
