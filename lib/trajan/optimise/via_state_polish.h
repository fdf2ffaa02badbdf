#pragma once

// The last digits of the via-state search (issue 14). The search (via_state_search.h) compares values only and ends
// where its simplex collapses onto a kink of F = sum_k max_i T*_ik: near the optimum several joints are the slowest
// of a segment together, and F falls only along the directions that keep them tied, which a simplex finds slowly
// (measured: up to 0.01 % above the 100-step grid bound). There F is smooth piece by piece, so the polish solves the
// epigraph NLP of the pieces that matter,
//
//   minimise sum_k T_k  over T_k and the via states (v, a)
//   subject to  T*_ik(states) <= T_k  for every joint i within 5 % of the slowest of segment k,
//               |v + a |a| / (2 J)| <= V  at every via point (a state that can be left within the limits; the
//                                          point's |a| then lowered onto |v| + a^2 / (2J) <= V, reachable too),
//               the via states within a trust region around the start,
//
// with T*_ik the jerk-limited solver's time optimum (profiles/jerk_limited_motion.h) and its slopes by central
// differences, solved by NLopt's SLQP (dense, quasi-Newton: Ipopt with L-BFGS made no progress in 3,000 iterations
// on a 4-joint, 4-via problem, SLSQP gained in 100). The joints it leaves out, blocked durations and the fixed-duration searches are then checked by
// evaluating the segments exactly (least_durations): the polish is kept only where that total is lower.

#include "trajan/optimise/nlp.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

struct ViaStatePolish {
  WaypointStates states;  // the polished states (durations: least_durations), the start's where no round gained
  double duration;        // sum of the durations [s]
  bool improved;          // a round lowered the exact total
  int rounds;             // NLPs solved: each re-centres the trust region and re-chooses the constrained joints
  int iterations;         // SLSQP's evaluations over all rounds
};

// `start` must have finite least durations (a result of search_via_states). Same preconditions as the search.
// Rounds end when one gains less than 1e-9 (relative) or after 10. Problems of more than 3 via points are polished
// window by window: 3 via points at a time (fewer where that would be more than 200 via variables: SLSQP is dense),
// the states at the window's ends held, the window moved on by one, in up to 3 sweeps. On the benchmark's 50-via
// problem, which had no polish before (a round of all its 600 variables took seconds), the result fell by 5.1e-5
// relative; on 36 random problems of 2-6 joints and 1-27 via points the results moved by -3.4e-5..+1.7e-6 relative
// against the whole-problem polish (a 6-joint, 15-via one took 1.5 s instead of 14, a 5-joint, 10-via one 4.3 s
// instead of 1.9).
ViaStatePolish polish_via_states(const Problem& problem, const WaypointStates& start, const NlpOptions& options);

}  // namespace trajan::optimise
