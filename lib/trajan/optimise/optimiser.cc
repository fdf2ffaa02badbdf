#include "trajan/optimise/optimiser.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "trajan/core/error.h"
#include "trajan/core/polynomial.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/optimise/grid_bound.h"
#include "trajan/optimise/min_time.h"
#include "trajan/optimise/smooth_transcription.h"
#include "trajan/optimise/via_state_polish.h"
#include "trajan/optimise/via_state_search.h"
#include "trajan/profiles/profile_registry.h"
#include "trajan/profiles/synchronised_motion.h"

namespace trajan::optimise {
namespace {

// Relative tolerance of the verification at exact extrema (issue 3).
constexpr double kLimitTolerance = 1e-6;
// The exact search's start (grid_start): a coarse grid optimum of kStartGridSteps steps per segment from the seed,
// at most kStartGridIterations iterations (measured: 20-65 on the tests' 20 random problems, 27-55 on the
// benchmark's, 68 on the default problem).
constexpr int kStartGridSteps = 20;
constexpr int kStartGridIterations = 500;
// The tolerance of the grid start, which only starts the search (trajan's interior point): solved to 1e-10 the
// benchmark's 10-via grid took 68 Ipopt iterations, half of them on digits the search does not need.
constexpr double kStartTolerance = 1e-6;
// Time-jerk's piecewise-constant-jerk stage (lower_by_grid): 100 steps per segment, fewer where the segments times
// the joints would exceed 1,800 jerk values (the default problem's size: 1.3 s for both stages there), at least 8.
constexpr int kTimeJerkGridSteps = 100;
constexpr int kTimeJerkGridJerks = 1800;
constexpr int kTimeJerkMinGridSteps = 8;

struct Seed {
  PiecewisePolynomial trajectory;
  WaypointStates states;
  std::string profile;
};

Seed make_seed(const Problem& problem) {
  const ProfileInfo& info = find_profile(problem.optimise.seed);
  if (!info.passes_via_points && problem.waypoints.size() > 2) {
    throw InvalidInput("optimise.seed '" + info.name +
                       "' does not pass through the via points; seed with a profile that does (e.g. double-s-stop)");
  }
  Problem seed_problem = problem;
  seed_problem.profile = problem.optimise.seed;
  try {
    PiecewisePolynomial trajectory = generate(seed_problem);
    WaypointStates states = states_along(trajectory, problem);
    return {std::move(trajectory), std::move(states), info.name};
  } catch (const InvalidInput& e) {
    // The book's double-S cannot synchronise joints with nonzero boundary velocities; the jerk-limited moves of
    // min_time.h, stopping at every via point, are the same seed there.
    if (info.name != "double-s-stop" && info.name != "double-s") throw;
    WaypointStates states = stopping_states(problem);
    check_jerk_limited_problem(problem);
    return {jerk_limited_trajectory(problem, states), std::move(states), info.name + " (jerk-limited moves)"};
  }
}

// Where, in normalised time, joint i of segment k exceeds the limit on derivative `order` (exact extrema).
std::vector<double> violations(const PiecewisePolynomial& t, int k, int joint, int order, double limit) {
  std::vector<double> found;
  const std::span<const double> c = t.coefficients(k, joint);
  const double T = t.breaks()[static_cast<std::size_t>(k) + 1] - t.breaks()[static_cast<std::size_t>(k)];
  const std::vector<double> d = polynomial::derivative(c, order + 1);
  for (double tau : polynomial::real_roots(d, 0.0, T)) {
    if (std::abs(polynomial::evaluate(c, tau, order)) > limit * (1.0 + 0.5 * kLimitTolerance)) found.push_back(tau / T);
  }
  return found;
}

// Verifies what the issue promises of every result: waypoints met at breaks in order, boundary states, limits at
// exact extrema within kLimitTolerance. A failure is a bug here, not bad input.
void verify(const PiecewisePolynomial& t, const Problem& problem) {
  const WaypointStates along = states_along(t, problem);  // throws when a waypoint is missed
  const double tol = 1e-7;
  const auto close = [tol](const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& scale) {
    for (int i = 0; i < a.size(); ++i) {
      const double s = std::isfinite(scale[i]) ? scale[i] : 1.0;
      if (std::abs(a[i] - b[i]) > tol * std::max(1.0, s)) return false;
    }
    return true;
  };
  const Eigen::VectorXd v_end = t.derivative_on_segment(t.num_segments() - 1, t.end_time(), 1);
  const Eigen::VectorXd a_end = t.derivative_on_segment(t.num_segments() - 1, t.end_time(), 2);
  if (!close(along.velocity.row(0).transpose(), problem.start_velocity(), problem.limits.velocity) ||
      !close(along.acceleration.row(0).transpose(), problem.start_acceleration(), problem.limits.acceleration) ||
      !close(v_end, problem.goal_velocity(), problem.limits.velocity) ||
      !close(a_end, problem.goal_acceleration(), problem.limits.acceleration)) {
    throw std::logic_error("the optimised trajectory misses a boundary velocity or acceleration");
  }
  const TrajectorySummary s =
      summarise(t, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
  if (s.max_violation > kLimitTolerance) {
    std::ostringstream m;
    m << "the optimised trajectory exceeds a limit by " << s.max_violation * 100 << " % at its exact extrema";
    throw std::logic_error(m.str());
  }
}

// One segment without times: every joint's time-optimal motion, time-synchronised at the smallest common duration.
NlpResult analytic_min_time(const Problem& problem, PiecewisePolynomial& trajectory) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<MotionState> from, to;
  std::vector<MotionLimits> limits;
  const Eigen::VectorXd v0 = problem.start_velocity(), a0 = problem.start_acceleration(),
                        v1 = problem.goal_velocity(), a1 = problem.goal_acceleration();
  for (int i = 0; i < problem.num_joints(); ++i) {
    from.push_back({problem.waypoints[0].q[i], v0[i], a0[i]});
    to.push_back({problem.waypoints[1].q[i], v1[i], a1[i]});
    limits.push_back(joint_motion_limits(problem, i));
  }
  const SynchronisedMotion motion = synchronise_motions(from, to, limits);
  trajectory = motion_polynomial(motion);
  NlpResult r;
  r.termination = Termination::kSuccess;
  r.status = motion.smallest ? "time optimum of every joint, synchronised"
                             : "time optimum of every joint, synchronised past a duration the search missed (the "
                               "common duration may not be the smallest)";
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.objective = trajectory.duration();
  return r;
}

std::string grid_name(int steps) { return "the " + std::to_string(steps) + "-step grid"; }

struct GridStart {
  GridBound grid;
  std::string solved_by;  // what solved it, as the summary names it
  int steps;              // per segment
};

// The start of the exact search (issue 14's way (a)): the optimum of a coarse grid transcription (grid_bound.h,
// kStartGridSteps piecewise-constant jerks per segment) from the seed's trajectory, solved to a start's precision by
// trajan's interior point (interior_point.cc), by Ipopt where that does not reach a feasible trajectory; none where
// neither does. For fixed durations the grid is a linear program, so its optimum carries no seed's phase structure, and
// it is the same from any start (to 1e-9 from the seed and from the search's best: repeating it only re-rolls the
// search). Measured against the former starts (the NLP's via states, then grid optima about the search's best, repeated
// while they gained 0.1 %): on 120 random problems of 2-6 joints and 1-10 via points 4.5 times faster in all, the
// results within -2.9e-5..+6.6e-5 relative, two above their 100-step bounds (by 0.0032 and 0.0009 %; the former starts:
// two, by 0.0004 and 0.0007 %); the benchmark's 10-via problem 0.87 -> 0.20 s. A 40-step grid ended lower on 29 of 60
// of those problems and higher on 9 (mean -6e-6 relative) in 1.6 times the time.
//
// Also the restart where the search ends on a blocked interval's edge (search_min_time): a kDefaultGridSteps grid
// about the search's result, to the options' tolerance (the interior point to 1e-6 stalled at its 500 iterations on
// 3 of 108 such grids, converging to 1e-9 in 53; Ipopt took ten times as long).
std::optional<GridStart> grid_start(const Problem& problem, int steps, const PiecewisePolynomial& from,
                                    double tolerance, const NlpOptions& options) {
  // A start only where the grid's trajectory keeps every limit and passes every waypoint (grid_bound.h).
  const auto usable = [](const GridBound& g) { return g.solver.termination == Termination::kSuccess && g.feasible; };
  const auto why_not = [](const GridBound& g) {
    return g.solver.termination == Termination::kSuccess ? g.infeasibility : g.solver.status;
  };
  NlpOptions coarse = options;
  coarse.max_iterations = std::min(options.max_iterations, kStartGridIterations);
  coarse.tolerance = tolerance;
  coarse.backend = "interior-point";
  GridStart start{grid_bound(problem, steps, coarse, from), "trajan's interior point (" + grid_name(steps) + " start)",
                  steps};
  if (!usable(start.grid)) {
    // Ipopt to the options' own precision: its first iterate within a start's (acceptable) one missed the waypoints
    // of a tiny-step problem by a tenth of their distance, and kept a limit violation of 9e-6 on a tests' problem.
    NlpOptions fine = options;
    fine.max_iterations = coarse.max_iterations;
    start = {grid_bound(problem, steps, fine, from),
             "ipopt (" + grid_name(steps) + " start; trajan's interior point: " + why_not(start.grid) + ")", steps};
  }
  if (!usable(start.grid)) return std::nullopt;
  return start;
}

// From a start the exact search between two polishes (via_state_polish.h: the search ends on kinks, the polish
// descends along them; the search after it leaves the polish's choice of constrained joints). Measured on the 20
// random problems of the tests: up to 0.03 % lower than the search alone.
ViaStatePolish exact_via_states(const Problem& problem, const WaypointStates& start, const NlpOptions& options,
                                int& evaluations) {
  const ViaStatePolish first = polish_via_states(problem, start, options);
  const ViaStateSearch search = search_via_states(problem, {first.states}, options);
  evaluations += search.evaluations;
  return polish_via_states(problem, search.states, options);
}

// One exact search from `states` (exact_via_states) and the exact total at `states` (least_durations), which the
// search never raises; its evaluations and wall clock are added to the result's figures.
struct SearchRun {
  ViaStatePolish reached;
  double start_duration;
};

SearchRun search_once(const Problem& problem, const WaypointStates& states, const NlpOptions& options,
                      OptimisationResult& r) {
  const auto began = std::chrono::steady_clock::now();
  const std::vector<double> at_start = least_durations(problem, states);
  SearchRun run{exact_via_states(problem, states, options, r.search_evaluations),
                std::accumulate(at_start.begin(), at_start.end(), 0.0)};
  r.search_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return run;
}

// The largest limit violation at exact extrema, relative (the solver figure a search's result reports).
double max_violation(const PiecewisePolynomial& t, const Problem& problem) {
  return summarise(t, problem.limits, problem.start_acceleration(), problem.goal_acceleration()).max_violation;
}

// What solved an NLP of these options, as the summary names it.
std::string backend_name(const NlpOptions& options) {
  return options.backend == "nlopt" ? "nlopt:" + options.nlopt_algorithm : options.backend;
}

// min-time through via points without waypoint times (issue 14): the exact search over the via states from the
// coarse grid's optimum (grid_start). The NLP (the cruise family, via points at zero acceleration) starts it too
// where NLopt is named, first, so that the solver the user chose solves a start (the grid's follows, the better
// kept), and where no grid converged; the seed's via states where the NLP failed or the best start ended above the
// seed. Fills the result's trajectory, solver, start and search figures.
void search_min_time(const Problem& problem, const NlpOptions& options, const Seed& seed, OptimisationResult& r) {
  const auto began = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  };
  // The search from `states` with what is left of the time bound, kept where it is the best so far (`name` its
  // start's).
  std::optional<ViaStatePolish> best;
  const auto search_from = [&](const WaypointStates& states, const std::string& name) {
    NlpOptions left = options;
    left.max_seconds = options.max_seconds - elapsed();
    SearchRun run = search_once(problem, states, left, r);
    if (!best || run.reached.duration < best->duration) {
      best = std::move(run.reached);
      r.start = name;
      r.start_duration = run.start_duration;
    }
  };
  const bool nlp_first = options.backend == "nlopt";
  NlpOptions grid_options = options;
  if (nlp_first) grid_options.on_iteration = nullptr;  // the NLP's iterations are the progress lines
  const auto coarse_grid = [&] {
    return grid_start(problem, kStartGridSteps, seed.trajectory, kStartTolerance, grid_options);
  };
  std::optional<GridStart> grid = nlp_first ? std::nullopt : coarse_grid();
  std::optional<PiecewisePolynomial> nlp_result;  // the NLP's trajectory, where it solved
  bool nlp_failed = false;
  if (!grid) {
    const std::unique_ptr<Nlp> nlp = min_time_nlp(problem, seed.states);
    r.solver = solve(*nlp, options);
    r.solved_by = backend_name(options);
    nlp_failed = r.solver.termination != Termination::kSuccess;
    if (nlp_failed) {
      // Its iterate need not pass the via points (an iteration or time limit, Ipopt's restoration failing under
      // jerk limits far below the others).
      search_from(seed.states, "the seed");
    } else {
      // The states where its trajectory passes the via points; where it meets one only within the NLP's tolerance
      // (a long excursion) the NLP's own.
      nlp_result = min_time_trajectory(*nlp, r.solver.x);
      search_from(find_states_along(*nlp_result, problem).value_or(min_time_states(*nlp, r.solver.x)), "the NLP");
    }
    if (nlp_first) grid = coarse_grid();
  }
  if (grid) {
    search_from(grid->grid.states, grid_name(kStartGridSteps));
    if (!nlp_first) {
      r.solver = grid->grid.solver;
      r.solved_by = grid->solved_by;
    }
  }
  // A grid whose steps cannot hold the seed's motions can lie above it (a random 6-joint problem of long excursions
  // between close waypoints: 551.9 s against the seed's 538.0 s), and so can the search from it.
  if (best->duration > seed.trajectory.duration() && !nlp_failed) {  // where the NLP failed the seed was a start
    search_from(seed.states, "the seed");
  }
  // A search ending on a blocked interval's edge (ends_at_blocked_edge) starts again from the fine grid about its
  // result, which moves along that edge as a smooth NLP. Measured on the 150 random problems of via_state_search.h
  // (jerk limits 1e-3 to 1e-2 of the accelerations), with the polish's units and reachability (via_state_polish.cc):
  // ended above their 100-step bounds 86 -> 2 (at most 0.163 % -> 0.0054 %) in 1.9 times the time; on 120 realistic
  // ones 11 restarts, 1 above before and after (README, Known limits).
  std::optional<GridStart> edge_grid;
  if (ends_at_blocked_edge(problem, best->states)) {
    edge_grid = grid_start(problem, kDefaultGridSteps, jerk_limited_trajectory(problem, best->states),
                           options.tolerance, grid_options);
    std::ostringstream m;
    m.precision(4);
    m << grid_name(kDefaultGridSteps) << " about its result, ";
    if (edge_grid) {
      m << "by " << edge_grid->solved_by << ", " << edge_grid->grid.solver.iterations << " iterations, "
        << 1e3 * edge_grid->grid.solver.seconds << " ms";
      search_from(edge_grid->grid.states, grid_name(kDefaultGridSteps) + " about the search's result");
    } else {
      m << "not solved: the search's result stands";
    }
    r.edge_restart = m.str();
  }
  // The result: the shortest of the search's trajectory, the NLP's and the grids' own (feasible at its exact
  // extrema; shorter where the exact motions cannot realise the grid's durations: on a random 2-joint problem a
  // 14 ms segment whose joints' common duration falls into a blocked interval, the next feasible one 13.7 s).
  PiecewisePolynomial result = jerk_limited_trajectory(problem, best->states);
  const GridStart* own = grid ? &*grid : nullptr;  // the shorter grid
  if (edge_grid && (!own || edge_grid->grid.duration < own->grid.duration)) own = &*edge_grid;
  const bool grid_shortest = own && own->grid.duration < result.duration() &&
                             (!nlp_result || own->grid.duration < nlp_result->duration());
  if (!grid_shortest && nlp_result && nlp_result->duration() <= result.duration()) {
    r.trajectory = std::move(*nlp_result);
    return;
  }
  if (nlp_failed) {  // the status names the NLP's end
    r.solver.status += " in the NLP; the result is the via-state search's, from " + r.start + "'s via states";
    r.solver.termination = Termination::kSuccess;
  }
  if (grid_shortest) {
    std::ostringstream m;
    m.precision(9);
    m << "; the result is " << grid_name(own->steps) << "'s own trajectory (" << own->grid.duration
      << " s): the exact motions through its via states took " << result.duration() << " s";
    r.solver.status += m.str();
    result = own->grid.trajectory;
  }
  r.solver.max_violation = max_violation(result, problem);
  r.trajectory = std::move(result);
}

OptimisationResult optimise_min_time(const Problem& problem, const NlpOptions& options) {
  check_jerk_limited_problem(problem);
  Seed seed = make_seed(problem);
  OptimisationResult r{seed.trajectory, seed.trajectory, seed.profile, seed.trajectory.duration(), {}, {}, 0, false,
                       {}, {}, 0, 0.0, {}};
  if (problem.waypoints.size() == 2 && !problem.has_times()) {
    r.solver = analytic_min_time(problem, r.trajectory);
    r.solved_by = "the jerk-limited state-to-state solver";
    r.analytic = true;
    return r;
  }
  // Not with waypoint times, nor with task-space rows (G-code): the feed inside a move is met by the caller's rounds
  // of segment duration bounds, which converge on the NLP's cruise-family moves and not on the search's time-optimal
  // ones (measured: eight rounds, each longer). The NLP is then the result.
  if (problem.has_times() || !problem.optimise.via_speed_limits.empty()) {
    const std::unique_ptr<Nlp> nlp = min_time_nlp(problem, seed.states);
    r.solver = solve(*nlp, options);
    r.solved_by = backend_name(options);
    r.trajectory = min_time_trajectory(*nlp, r.solver.x);
  } else {
    search_min_time(problem, options, seed, r);
  }
  r.solver.objective = r.trajectory.duration();
  return r;
}

// w_t T + w_j sum_i integral (qddd_i / jmax_i)^2 of any trajectory (min-jerk: w_t = 0, w_j = 1), as the smooth
// transcription defines it.
double smooth_objective_value(const PiecewisePolynomial& t, const Problem& problem, const SmoothObjective& o) {
  const std::vector<double> jerk = t.integral_of_squared(3);
  double cost = 0.0;
  for (int i = 0; i < problem.num_joints(); ++i)
    cost += jerk_cost_weight(problem.limits.jerk[i]) * jerk[static_cast<std::size_t>(i)];
  return o.duration ? cost : o.weight_time * t.duration() + o.weight_jerk * cost;
}

// time-jerk with a small jerk weight must approach the minimum time (issue 14), whose bang-bang optimum one quintic
// per segment cannot hold (on the default problem 1.7471 s at every w_j <= 0.01, against 1.6419 s): the grid
// transcription of kTimeJerkGridSteps piecewise-constant jerks per segment (grid_bound.h), started from the min-time
// optimum, is solved too, and kept where its objective is lower, or where the quintic NLP did not converge (jerk
// limits far below the others: Ipopt's Search_Direction_Becomes_Too_Small). Returns what the status says of it.
std::string lower_by_grid(const Problem& problem, const NlpOptions& options, const SmoothObjective& objective,
                          OptimisationResult& r) {
  try {
    check_jerk_limited_problem(problem);
  } catch (const InvalidInput& e) {
    return std::string("; no piecewise-constant-jerk stage: ") + e.what();
  }
  const auto began = std::chrono::steady_clock::now();
  // Ipopt whatever the backend: the grid is large and sparse (grid_bound.h); min-time then starts from its own
  // coarse grid, not from NLopt's NLP.
  NlpOptions quiet = options;
  quiet.on_iteration = nullptr;
  quiet.backend = "ipopt";
  const OptimisationResult fastest = optimise_min_time(problem, quiet);
  if (fastest.solver.termination != Termination::kSuccess) {
    return "; no piecewise-constant-jerk stage: min-time ended with " + fastest.solver.status;
  }
  const int segments = static_cast<int>(problem.waypoints.size()) - 1;
  const int steps = std::clamp(kTimeJerkGridJerks / (segments * problem.num_joints()), kTimeJerkMinGridSteps,
                               kTimeJerkGridSteps);
  const GridBound grid =
      grid_optimum(problem, steps, quiet, fastest.trajectory, {objective.weight_time, objective.weight_jerk});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  r.solver.seconds += seconds;
  const bool quintic_solved = r.solver.termination == Termination::kSuccess;
  const double quintic = smooth_objective_value(r.trajectory, problem, objective);
  const double constant_jerk = smooth_objective_value(grid.trajectory, problem, objective);
  std::ostringstream m;
  m << (quintic_solved ? "" : " in the quintic NLP") << "; " << steps
    << " constant-jerk steps per segment from the min-time optimum (" << std::setprecision(3) << seconds << " s) ";
  m.precision(9);
  if (!grid.feasible) {
    m << "not taken: " << grid.infeasibility;
  } else if (!quintic_solved || constant_jerk < quintic) {
    m << "reach " << constant_jerk;
    if (quintic_solved) m << " against the quintic segments' " << quintic;
    m << ", taken";
    r.trajectory = grid.trajectory;
    r.solver.objective = constant_jerk;
    r.solver.max_violation = grid.solver.max_violation;
    r.solver.termination = Termination::kSuccess;
  } else {
    m << "reach " << constant_jerk << ", the quintic segments " << quintic << ": not taken";
  }
  return m.str();
}

OptimisationResult optimise_smooth(const Problem& problem, const NlpOptions& options) {
  const OptimiseSpec& spec = problem.optimise;
  SmoothObjective objective{std::nullopt, spec.weight_time, spec.weight_jerk};
  if (spec.objective == "min-jerk") {
    if (problem.has_times()) {
      const double given = problem.times().back() - problem.times().front();
      if (spec.duration && std::abs(*spec.duration - given) > 1e-9 * given) {
        std::ostringstream m;
        m << "optimise.duration = " << *spec.duration << " s contradicts the waypoint times, which span " << given
          << " s; give one or the other";
        throw InvalidInput(m.str());
      }
      objective.duration = given;
    } else if (!spec.duration) {
      throw InvalidInput("optimise.duration is missing: min-jerk needs the total time (the jerk falls as T^-5)");
    } else {
      objective.duration = spec.duration;
    }
  }
  Seed seed = make_seed(problem);
  const double seed_duration = seed.trajectory.duration();
  WaypointStates start = seed.states;
  if (objective.duration && !problem.has_times()) {
    // Stretch the seed to the required duration: durations by lambda, velocities by 1/lambda, ...
    const double lambda = *objective.duration / seed_duration;
    for (double& T : start.durations) T *= lambda;
    start.velocity /= lambda;
    start.acceleration /= lambda * lambda;
  }
  const int segments = static_cast<int>(problem.waypoints.size()) - 1;
  Checkpoints checkpoints = uniform_checkpoints(segments);
  // The seed's own objective, on the seed trajectory (stretched to the duration for min-jerk).
  const PiecewisePolynomial seed_at_duration =
      objective.duration ? seed.trajectory.time_scaled(*objective.duration / seed_duration) : seed.trajectory;
  OptimisationResult r{seed.trajectory, seed.trajectory, seed.profile,
                       smooth_objective_value(seed_at_duration, problem, objective), {}, backend_name(options), 0,
                       false, {}, {}, 0, 0.0, {}};
  constexpr int kMaxRefinements = 8;
  for (;;) {
    const std::unique_ptr<Nlp> nlp = smooth_nlp(problem, objective, checkpoints, start);
    const int iterations_before = r.solver.iterations;
    const double seconds_before = r.solver.seconds;
    r.solver = solve(*nlp, options);
    r.solver.iterations += iterations_before;
    r.solver.seconds += seconds_before;
    start = unpack_states(problem, r.solver.x);
    r.trajectory = quintic_trajectory(problem, start);
    if (r.solver.termination != Termination::kSuccess || r.refinements == kMaxRefinements) break;
    // Exchange step: impose the limits also at the exact extrema that exceed them, tracked from now on.
    bool added = false;
    const Eigen::VectorXd* limits[3] = {&problem.limits.velocity, &problem.limits.acceleration,
                                        &problem.limits.jerk};
    for (int k = 0; k < segments; ++k) {
      for (int i = 0; i < problem.num_joints(); ++i) {
        for (int order = 1; order <= 3; ++order) {
          const double limit = (*limits[order - 1])[i];
          if (!std::isfinite(limit)) continue;
          for (double s : violations(r.trajectory, k, i, order, limit)) {
            checkpoints.tracked.push_back({k, i, order, s});
            added = true;
          }
        }
      }
    }
    if (!added) break;
    ++r.refinements;
  }
  if (!objective.duration) r.solver.status += lower_by_grid(problem, options, objective, r);
  return r;
}

}  // namespace

NlpOptions solver_options(const std::string& solver) {
  NlpOptions o;
  if (solver == "ipopt") return o;
  if (solver == "nlopt") {
    o.backend = "nlopt";
    return o;
  }
  if (solver.rfind("nlopt:", 0) == 0) {
    o.backend = "nlopt";
    o.nlopt_algorithm = solver.substr(6);
    if (o.nlopt_algorithm == "slsqp" || o.nlopt_algorithm == "mma" || o.nlopt_algorithm == "ccsaq") return o;
  }
  throw InvalidInput("solver '" + solver + "' is not one of ipopt, nlopt, nlopt:slsqp, nlopt:mma, nlopt:ccsaq");
}

OptimisationResult optimise(const Problem& problem, const NlpOptions& options) {
  problem.validate();
  const std::string& objective = problem.optimise.objective;
  if (objective != "min-time" && objective != "min-jerk" && objective != "time-jerk") {
    throw InvalidInput("optimise.objective '" + objective + "' is not min-time, min-jerk or time-jerk" +
                       (objective == "path-min-time" ? " (path-min-time is path_min_time, lib/trajan/path)" : ""));
  }
  OptimisationResult r =
      objective == "min-time" ? optimise_min_time(problem, options) : optimise_smooth(problem, options);
  if (r.solver.termination == Termination::kSuccess) verify(r.trajectory, problem);
  return r;
}

bool search_min_time_from(const Problem& problem, const WaypointStates& start, const std::string& start_name,
                          const NlpOptions& options, OptimisationResult& result) {
  if (!result.start_duration) throw std::logic_error("search_min_time_from: the result is not the via-state search's");
  const SearchRun run = search_once(problem, start, options, result);
  PiecewisePolynomial trajectory = jerk_limited_trajectory(problem, run.reached.states);
  if (trajectory.duration() >= result.trajectory.duration()) return false;
  verify(trajectory, problem);
  result.start = start_name;
  result.start_duration = run.start_duration;
  result.solver.objective = trajectory.duration();
  result.solver.max_violation = max_violation(trajectory, problem);
  result.trajectory = std::move(trajectory);
  return true;
}

}  // namespace trajan::optimise
