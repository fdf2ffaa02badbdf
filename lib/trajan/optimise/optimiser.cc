#include "trajan/optimise/optimiser.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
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
// Steps per segment of the coarse grid optimum that starts the second via-state search and its Ipopt iterations at
// most (measured: 12-43 on the tests' random problems, 43 under the Panda's published limits).
constexpr int kSeedGridSteps = 20;
constexpr int kSeedGridIterations = 500;
// The tolerances of a solve that only starts the search: Ipopt stops at the first iterate within kStartAcceptable.
// The seed grid: solved to 1e-10 the benchmark's 10-via grid took 68 iterations, half of them on digits the search
// does not need (34 iterations, the 20 random problems' results within 5e-6 relative of those from the fully solved
// grid, all still below their 100-step bounds). The NLP of a problem of more than kMaxRestartedViaStates joint via
// states, which only starts the grid and the search: on the benchmark's 50-via problem 167 -> 88 iterations,
// 1.94 -> 0.92 s (its last 79 iterations lowered it by 2.7e-6 relative), the whole run 6.1 -> 5.2 s; on 23 random
// problems of 3-6 joints and 11-60 via points 57.2 -> 50.9 s in all, 20 faster (by up to 24 %), two slower (6 joints
// through 18 and 21 via points, by 24 and 7 %), the results within -9.4e-6..+2.1e-5 relative.
constexpr double kStartTolerance = 1e-6;
constexpr double kStartAcceptable = 1e-5;
// The seed grid is solved for the joints within this fraction of the slowest of some segment alone (as the polish
// constrains them, via_state_polish.h): the others have slack everywhere and keep their via states.
constexpr double kSeedGridNearlySlowest = 0.05;
// A grid start about the best so far is tried again while the last one lowered it by more than this fraction, at
// most this many times, on problems of at most this many joint via states: a grid optimum about a better trajectory
// leads the search into basins the one before did not (the bound test's problem 17, 4 joints, 5 via points: 6.8324 s
// from the NLP's start, 6.81283 s from the first grid start, 6.81252 s from the second, below its 100-step bound
// 6.81261 s; the benchmark's 2- and 10-via problems gain 0.006 % and 0.07 % from the first and stop there). On its
// 50-via problem (300 joint via states) a second restart took 5.3 s for 1.3e-5 lower. Larger problems take one grid
// start, from the NLP's via states, and no search from those: on 18 random problems of 4-6 joints and 12-27 via
// points that search and a grid start from its result took 2.0-13.9 s and ended within -1.6e-5..+6.9e-5 relative of
// the one grid start's 1.2-2.7 s (the benchmark's 50-via problem: 81.87422 s in 7.5 s against 81.87263 s in 5.7 s).
// Not on smaller ones: a 6-joint, 8-via problem ended 0.37 % higher from one grid start alone.
constexpr double kGridRestartGain = 1e-3;
// Time-jerk's piecewise-constant-jerk stage (lower_by_grid): 100 steps per segment, fewer where the segments times
// the joints would exceed 1,800 jerk values (the default problem's size: 1.3 s for both stages there), at least 8.
constexpr int kTimeJerkGridSteps = 100;
constexpr int kTimeJerkGridJerks = 1800;
constexpr int kTimeJerkMinGridSteps = 8;
constexpr int kMaxGridRestarts = 4;
constexpr int kMaxRestartedViaStates = 60;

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

// The problem for the joints `joints` alone, in that order.
Problem with_joints(const Problem& problem, const std::vector<int>& joints) {
  const auto pick = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return x(joints); };
  Problem p = problem;
  p.limits = {pick(problem.limits.velocity), pick(problem.limits.acceleration), pick(problem.limits.jerk)};
  for (Waypoint& w : p.waypoints) {
    w.q = pick(w.q);
    if (w.qd) w.qd = pick(*w.qd);
    if (w.qdd) w.qdd = pick(*w.qdd);
  }
  return p;
}

// Solves that only start the search stop at a start's precision.
void as_start(NlpOptions& options) {
  options.tolerance = kStartTolerance;
  options.acceptable_tolerance = kStartAcceptable;
  options.acceptable_iterations = 1;
}

// The second start: a coarse grid optimum (grid_bound.h) from the trajectory of `states`, solved for the joints
// within kSeedGridNearlySlowest of the slowest of some segment alone, the others keeping their via states; none where
// Ipopt does not converge. Measured: on the benchmark's 2-via problem 2 of the 6 joints, the grid 157 -> 31 ms and
// the result 4.93741 -> 4.93737 s; on its 10-via problem all 6; on the 20 random problems of the tests 58 of their
// 80 joints, every result within 4e-6 relative of the whole grid's start and below its 100-step bound (so on 20
// other random problems, seeds 800-819, within 5e-5).
std::optional<WaypointStates> seed_grid_states(const Problem& problem, const WaypointStates& states,
                                               const NlpOptions& options) {
  const Eigen::MatrixXd least = joint_least_durations(problem, states);
  const Eigen::ArrayXd nearly_slowest =
      (1.0 - kSeedGridNearlySlowest) * Eigen::Map<const Eigen::ArrayXd>(states.durations.data(), least.rows());
  std::vector<int> joints;
  for (int i = 0; i < problem.num_joints(); ++i) {
    if ((least.col(i).array() >= nearly_slowest).any()) joints.push_back(i);
  }
  const Problem sub = with_joints(problem, joints);
  const WaypointStates sub_states{states.durations, states.velocity(Eigen::all, joints),
                                  states.acceleration(Eigen::all, joints)};
  NlpOptions coarse = options;
  coarse.on_iteration = nullptr;
  coarse.max_iterations = kSeedGridIterations;
  as_start(coarse);
  // trajan's interior point (interior_point.cc), Ipopt where it does not converge.
  coarse.backend = "interior-point";
  const PiecewisePolynomial from = jerk_limited_trajectory(sub, sub_states);
  GridBound grid = grid_bound(sub, kSeedGridSteps, coarse, from);
  if (grid.solver.termination != Termination::kSuccess) {
    coarse.backend = "ipopt";
    grid = grid_bound(sub, kSeedGridSteps, coarse, from);
  }
  if (grid.solver.termination != Termination::kSuccess) return std::nullopt;
  WaypointStates merged = states;
  merged.durations = grid.states.durations;
  merged.velocity(Eigen::all, joints) = grid.states.velocity;
  merged.acceleration(Eigen::all, joints) = grid.states.acceleration;
  return merged;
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

OptimisationResult optimise_min_time(const Problem& problem, const NlpOptions& options) {
  check_jerk_limited_problem(problem);
  Seed seed = make_seed(problem);
  OptimisationResult r{seed.trajectory, seed.trajectory, seed.profile, seed.trajectory.duration(), {}, 0, false, {}, 0,
                       0.0};
  if (problem.waypoints.size() == 2 && !problem.has_times()) {
    r.solver = analytic_min_time(problem, r.trajectory);
    r.analytic = true;
    return r;
  }
  // The NLP passes the via points at zero acceleration in its seed's phase structure; the exact search frees both.
  // Not with task-space rows (G-code): the feed inside a move is met by the caller's rounds of segment duration
  // bounds, which converge on the NLP's cruise-family moves and not on the search's time-optimal ones (measured:
  // eight rounds, each longer).
  const bool searched = !problem.has_times() && problem.optimise.via_speed_limits.empty();
  const int via_states = problem.num_joints() * (static_cast<int>(problem.waypoints.size()) - 2);
  const bool small = via_states <= kMaxRestartedViaStates;
  const std::unique_ptr<Nlp> nlp = min_time_nlp(problem, seed.states);
  NlpOptions nlp_options = options;
  if (searched && !small) as_start(nlp_options);
  r.solver = solve(*nlp, nlp_options);
  r.trajectory = min_time_trajectory(*nlp, r.solver.x);
  if (searched) {
    const bool nlp_solved = r.solver.termination == Termination::kSuccess;
    if (nlp_solved) r.nlp_duration = r.trajectory.duration();
    // Two starts or more, each with half the time: the NLP's via states, then a coarse grid optimum's (grid_bound.h,
    // 20 steps per segment) started from the first search's best trajectory: the grid's own structure near it, from
    // which the exact search reaches basins the first did not; again from the best while that gains
    // (kGridRestartGain), as long as the first half of the time lasts; problems of more than kMaxRestartedViaStates
    // joint via states take the grid start alone, from the NLP's via states (the NLP solved to a start's precision
    // only, kStartTolerance). Measured on the 20 random problems of the tests
    // against the former second start, a 16-step grid from the stopping seed, in the same total time: problem 17
    // (4 joints, 5 via points) 0.057 % lower (it had ended 0.047 % above the 100-step bound), the others within
    // +0.003 / -0.003 %; at 8 steps the grid gained nothing. From a 16-step grid problem 17 ends 0.003 % above its
    // 100-step bound, from a 20-step one 0.002 % below, the others within +0.003 / -0.003 %. The stopping states as
    // a start gained nothing on 25 random problems.
    const auto began = std::chrono::steady_clock::now();
    NlpOptions half = options;
    half.max_seconds = options.max_seconds / 2.0;
    // The states where the NLP's trajectory passes the via points; where it meets one only within the NLP's
    // tolerance (a long excursion) the NLP's own; where the NLP stopped short (an iteration or time limit, Ipopt's
    // restoration failing under jerk limits far below the others), whose iterate need not pass them, the seed's.
    const WaypointStates start =
        nlp_solved ? find_states_along(r.trajectory, problem).value_or(min_time_states(*nlp, r.solver.x))
                   : seed.states;
    std::optional<ViaStatePolish> best;
    if (small) best = exact_via_states(problem, start, half, r.search_evaluations);
    for (int restart = 0; restart < (small ? kMaxGridRestarts : 1); ++restart) {
      const std::optional<WaypointStates> grid = seed_grid_states(problem, best ? best->states : start, options);
      if (!grid) break;
      ViaStatePolish next = exact_via_states(problem, *grid, half, r.search_evaluations);
      const bool gained = best && next.duration < best->duration * (1.0 - kGridRestartGain);
      if (!best || next.duration < best->duration) best = std::move(next);
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      if (!gained || elapsed > half.max_seconds) break;
    }
    if (!best) best = exact_via_states(problem, start, half, r.search_evaluations);  // no grid start converged
    r.search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    PiecewisePolynomial searched = jerk_limited_trajectory(problem, best->states);
    if (!nlp_solved) {
      // The result is the search's, verified as every result is; the status still names the NLP's.
      r.solver.status += " in the NLP; the result is the via-state search's, from the seed's via states";
      r.solver.termination = Termination::kSuccess;
      r.solver.max_violation =
          summarise(searched, problem.limits, problem.start_acceleration(), problem.goal_acceleration())
              .max_violation;
      r.trajectory = std::move(searched);
    } else if (!small || searched.duration() < r.trajectory.duration()) {
      // A large problem's NLP, solved to a start's precision (as_start), is a start and never the result.
      r.trajectory = std::move(searched);
    }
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
  // Ipopt whatever the backend: the grid is large and sparse (grid_bound.h), and so is the min-time NLP.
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
                       smooth_objective_value(seed_at_duration, problem, objective), {}, 0, false, {}, 0, 0.0};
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

}  // namespace trajan::optimise
