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
// both subject to |v|, |a|, |j| <= the limits at fixed points of every segment (normalised times s in [0, 1]) and at
// tracked extrema: where the caller (optimiser.cc) found a limit exceeded between the points, a constraint on the
// exact interior extremum of that quantity, whose location tau*(x) is recomputed at every evaluation (a root of the
// next derivative). Its gradient is the partial derivative at fixed tau* (envelope theorem), its Hessian the Schur
// complement H_xx - H_xt H_tx / H_tt with tau as an extra variable; so the limits hold on the continuous trajectory
// after one or two rounds. The integral is exact (closed form); derivatives exact (ceres::Jet and second-order
// forward mode).

#include <limits>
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

// The weight of a joint's integral of squared jerk in both objectives: 1 / jmax^2, or 1 without a jerk limit.
inline double jerk_cost_weight(double jerk_limit) {
  return jerk_limit < std::numeric_limits<double>::infinity() ? 1.0 / (jerk_limit * jerk_limit) : 1.0;
}

// An interior extremum of derivative `order` (1..3) of one joint in one segment, found near normalised time s.
struct TrackedExtremum {
  int segment = 0, joint = 0, order = 1;
  double s = 0.5;
};

struct Checkpoints {
  std::vector<std::vector<double>> fixed;  // fixed[k]: normalised times in segment k
  std::vector<TrackedExtremum> tracked;
};

std::unique_ptr<Nlp> smooth_nlp(const Problem& problem, const SmoothObjective& objective,
                                const Checkpoints& checkpoints, const WaypointStates& start);

// The default checkpoints: s = 0, 1/8, ..., 1 in every segment, nothing tracked.
Checkpoints uniform_checkpoints(int segments);

// The quintic trajectory with these states.
PiecewisePolynomial quintic_trajectory(const Problem& problem, const WaypointStates& states);

}  // namespace trajan::optimise
