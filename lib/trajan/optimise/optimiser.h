#pragma once

// `trajan optimise` as a library call: seed, transcribe, solve, rebuild, verify (issue 3). Three objectives:
//  - min-time: without waypoint times the exact search over the via states of via_state_search.h (issue 14),
//    started from a coarse grid optimum's (grid_bound.h); with them (or task-space rows) the jerk-limited
//    transcription of min_time.h (the cruise family, via points at zero acceleration);
//  - min-jerk: quintic segments through the waypoints, total time fixed, time allocation and via states free
//    (smooth_transcription.h), minimising sum_i integral (qddd_i / jmax_i)^2 dt;
//  - time-jerk: the same segments minimising w_t T + w_j sum_i integral (qddd_i / jmax_i)^2 dt (Gasparetto &
//    Zanotto 2007), T free.

#include <optional>
#include <string>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/optimise/nlp.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

struct OptimisationResult {
  PiecewisePolynomial trajectory;  // the optimum (or the last iterate, when the solver did not succeed)
  PiecewisePolynomial seed;        // the analytic trajectory that started the NLP
  std::string seed_profile;        // its profile name
  double seed_objective = 0.0;     // the objective at the seed (min-time: its duration)
  NlpResult solver;                // termination, status, iterations, time, objective, violation
  std::string solved_by;           // what `solver` is of: "ipopt", "nlopt:slsqp", "trajan's interior point (...)", ...
  int refinements = 0;             // smooth objectives: re-solves after adding the points where a limit was exceeded
  // min-time between two waypoints without times: the jerk-limited state-to-state solver's time-synchronised optimum
  // (profiles/synchronised_motion.h), exact, where the NLP's transcription (the cruise family) cannot represent every
  // optimum (nonzero boundary accelerations); no NLP is solved.
  bool analytic = false;
  // min-time through via points without waypoint times: where the exact via-state search (via_state_search.h)
  // that gave the result started ("the 20-step grid", "the NLP", "the seed", or search_min_time_from's start, e.g.
  // "the 100-step grid bound") and the exact total at the start's via states (least_durations), which the search
  // never raises; its evaluations and wall clock [s] over all its starts.
  std::string start;
  std::optional<double> start_duration;
  int search_evaluations = 0;
  double search_seconds = 0.0;
  // Where the search ended on a blocked interval's edge (via_state_search.h, ends_at_blocked_edge) and searched again
  // from the 100-step grid about its result: that grid, what solved it, its iterations and wall clock; else empty.
  std::string edge_restart;
};

// The solver string "ipopt", "nlopt" or "nlopt:ALGORITHM" as options (throws InvalidInput for anything else).
NlpOptions solver_options(const std::string& solver);

// Throws InvalidInput for a problem the objective cannot take (naming field, waypoint, joint and value); a result
// that fails verification (limits at exact extrema within 1e-6 relative, waypoints, boundary states) is a
// std::logic_error. Solver non-convergence is not an exception: see result.solver.termination.
OptimisationResult optimise(const Problem& problem, const NlpOptions& options);

// A min-time result of the via-state search (result.start_duration set) searched again from other via states, e.g. a
// grid bound's (grid_bound.h): their exact total is at most the grid's duration wherever the exact motions realise
// its segment durations, so a bound below the result gives a start that ends below it. Where the search from `start` ends shorter, `result` becomes its (verified) trajectory,
// `start_name` its start; its evaluations and time are added either way. Returns whether the result changed.
bool search_min_time_from(const Problem& problem, const WaypointStates& start, const std::string& start_name,
                          const NlpOptions& options, OptimisationResult& result);

}  // namespace trajan::optimise
