#pragma once

// The smooth objectives (issue 3), min-jerk and time-jerk, on quintic segments: segment k of joint i is the quintic
// Hermite polynomial fixed by the waypoint positions, the states (v, a) at both ends and the duration T_k. The NLP
// variables are the durations and the via states (waypoint_states.h); positions and C2 continuity hold by
// construction, and with no active limit the min-jerk optimum is the C4 quintic spline (its optimality conditions
// are the spline's continuity conditions), the single segment the 10-15-6 quintic (Flash & Hogan 1985).
//
//   min-jerk:  minimise sum_i (1 / jmax_i^2) sum_k integral_0^T_k qddd_ik^2   s.t. sum_k T_k = duration
//   time-jerk: minimise w_t sum_k T_k + w_j sum_i (1 / jmax_i^2) sum_k integral_0^T_k qddd_ik^2
//
// both subject to |v|, |a|, |j| <= the limits at given points of every segment (normalised times s in [0, 1]). The
// caller (optimiser.cc) checks the exact extrema of the result and adds the points where a limit is exceeded, until
// none is: the limits then hold on the continuous trajectory. The integral is exact (closed form); derivatives are
// exact (ceres::Jet).

#include <memory>
#include <optional>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/optimise/nlp.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

struct SmoothObjective {
  std::optional<double> duration;  // set: min-jerk with this total time [s]; empty: time-jerk
  double weight_time = 1.0;
  double weight_jerk = 1.0;
};

// checkpoints[k]: normalised times in segment k where the limits are imposed.
std::unique_ptr<Nlp> smooth_nlp(const Problem& problem, const SmoothObjective& objective,
                                const std::vector<std::vector<double>>& checkpoints, const WaypointStates& start);

// The default checkpoints: s = 0, 1/8, ..., 1 in every segment.
std::vector<std::vector<double>> uniform_checkpoints(int segments);

// The quintic trajectory with these states.
PiecewisePolynomial quintic_trajectory(const Problem& problem, const WaypointStates& states);

}  // namespace trajan::optimise
