#pragma once

// Minimum time through via points with the via states free (issue 14). For given velocities and accelerations at
// every waypoint each segment's least duration is exact and analytic: every joint's time-optimal state-to-state
// motion (profiles/jerk_limited_motion.h), the segment as long as its slowest joint. So the problem is
//
//   minimise F(s) = sum_k T_k(s),  T_k = the segment's time-synchronised duration (at least max_i T*_i(s_k, s_k+1)
//   and the segment's lower bound, past every joint's blocked durations: what the trajectory will take),
//
// over the via states s = (v, a), with no phase structure fixed: at every s the solver picks each segment's fastest
// family, so the search cannot stall in a seed's structure, and every point it visits is a feasible trajectory
// (limits held exactly). F is piecewise smooth with kinks (where the slowest joint or a family changes) and jumps (where a joint's short
// durations vanish into a blocked interval), so gradient methods mislead: tried and measured, an Ipopt epigraph NLP
// with difference slopes crossed the jumps into infeasible points, a trust-region SLP converged linearly (300
// iterations for 0.5 %), L-BFGS on a smoothed maximum stalled at kinks. Subplex (NLopt's LN_SBPLX: Nelder-Mead on
// changing subspaces), which compares exact values only, reached the lowest values in the fewest evaluations.
// Each evaluation recomputes only the segments whose via states changed.
//
// F has local minima in s (measured: different starts end up to 1 % apart on random 4-via problems), so the search
// runs from several starts and keeps the best; what is left is reported against the independent grid bound
// (grid_bound.h).

#include <string>
#include <vector>

#include "trajan/optimise/nlp.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

struct ViaStateSearch {
  WaypointStates states;  // the best via states; durations max(lower bound, slowest joint's optimum)
  double duration;        // sum of the durations [s]
  int evaluations;        // of F, over all starts
  int best_start;         // index of the start the best came from
};

// Each segment's least duration for these via states (the states' own durations are ignored) as the trajectory
// takes it: the slowest joint's time optimum, at least optimise.min_segment_durations, synchronised past blocked
// and missed durations (profiles/synchronised_motion.h); infinity where a state cannot be reached or left within
// the limits.
std::vector<double> least_durations(const Problem& problem, const WaypointStates& states);
// T*_ik: joint i's own least duration over segment k, infinity where a state cannot be reached or left within the
// limits; all of them as a (segments x joints) matrix.
double joint_least_duration(const Problem& problem, const WaypointStates& states, int segment, int joint);
Eigen::MatrixXd joint_least_durations(const Problem& problem, const WaypointStates& states);

// Whether the search's states sit on a jump of F: some segment's duration (states.durations, the least durations)
// within kBlockedEdge = 1e-4 relative below the start of a joint's blocked interval. There the joint's fastest
// motion family ends (beyond it the next feasible duration is the interval's end: 8.1 -> 26.7 s for a 1e-6 change of
// a via state on a random 4-joint problem with jerk limits a hundredth of the accelerations), and the feasible via
// states around the optimum form a thin region along that edge, which a search comparing values cannot follow.
// Measured on 150 random problems at that scale (random_moving_ends_problem), 87 of whose searches ended above their
// 100-step bound: 108 ended on such an edge, against 9 of 120 realistic problems.
bool ends_at_blocked_edge(const Problem& problem, const WaypointStates& states);

// The search from each of `starts` (via states clamped into the limits), within options.max_seconds overall. The
// problem has no waypoint times, no task-space rows (optimise.via_speed_limits) and at least one via point.
ViaStateSearch search_via_states(const Problem& problem, const std::vector<WaypointStates>& starts,
                                 const NlpOptions& options);

}  // namespace trajan::optimise
