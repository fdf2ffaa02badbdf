// Issue 14: min-time through via points with the via states free, checked against the independent grid bound.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>

#include "support/random_problems.h"
#include "trajan/core/error.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/optimise/active_limits.h"
#include "trajan/optimise/grid_bound.h"
#include "trajan/optimise/optimiser.h"
#include "trajan/optimise/min_time.h"
#include "trajan/optimise/via_state_polish.h"
#include "trajan/optimise/via_state_search.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/jerk_limited_motion.h"
#include "trajan/profiles/joint_motion.h"

namespace trajan::optimise {
namespace {

using Catch::Matchers::WithinRel;

using test::describe;
using test::random_via_problem;

Problem one_joint(double q0, double q1, double V, double A, double J) {
  return test::problem_through({Eigen::VectorXd::Constant(1, q0), Eigen::VectorXd::Constant(1, q1)}, V, A, J);
}

double limit_violation(const PiecewisePolynomial& t, const Problem& p) {
  return summarise(t, p.limits, p.start_acceleration(), p.goal_acceleration()).max_violation;
}

// `trajan optimise --verify`'s flow without the CLI: the optimum, the better of the 100-step bounds from the stopping
// seed and from the optimum, and where the bound is below, the search again from its via states.
struct VerifiedOptimum {
  OptimisationResult result;
  GridBound bound;
  double search;  // the optimum before the restart [s]
};

VerifiedOptimum optimise_and_verify(const Problem& p) {
  const NlpOptions options = solver_options("ipopt");
  OptimisationResult r = optimise(p, options);
  REQUIRE(r.solver.termination == Termination::kSuccess);
  const GridBound from_seed = grid_bound(p, kDefaultGridSteps, options);
  const GridBound from_optimum = grid_bound(p, kDefaultGridSteps, options, r.trajectory);
  REQUIRE((from_seed.feasible || from_optimum.feasible));
  GridBound bound = better_bound(from_seed, from_optimum);
  const double search = r.trajectory.duration();
  if (bound.duration < search) CHECK(search_min_time_from(p, bound.states, "the bound", options, r));
  return {std::move(r), std::move(bound), search};
}

// The plain search's result (no --verify) and the 100-step bound, from the stopping seed or from that result.
struct PlainOptimum {
  OptimisationResult result;
  GridBound bound;
};

PlainOptimum optimise_against_bound(const Problem& p, bool bound_from_result) {
  const NlpOptions options = solver_options("ipopt");
  OptimisationResult r = optimise(p, options);
  GridBound bound = bound_from_result ? grid_bound(p, kDefaultGridSteps, options, r.trajectory)
                                      : grid_bound(p, kDefaultGridSteps, options);
  REQUIRE(bound.feasible);
  return {std::move(r), std::move(bound)};
}

TEST_CASE("grid bound, one segment: never below the analytic time optimum, within 0.1 % of it at 100 steps",
          "[optimise][grid_bound]") {
  // Any state to any state (nonzero qd and qdd at both ends): the grid trajectory is feasible, so it cannot be
  // faster than the exact optimum; and it resolves the optimum's switching times finely enough to come within 0.1 %.
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int c = 0; c < 8; ++c) {
    const double V = 2.0, A = 4.0, J = 20.0;
    Problem p = one_joint(0.0, 2.0 * u(rng), V, A, J);
    // Boundary states that can be held within the limits: |v + a|a|/(2J)| <= V.
    const double v0 = 0.6 * V * u(rng), a0 = 0.6 * A * u(rng), v1 = 0.6 * V * u(rng), a1 = 0.6 * A * u(rng);
    p.waypoints[0].qd = Eigen::VectorXd::Constant(1, v0);
    p.waypoints[0].qdd = Eigen::VectorXd::Constant(1, a0);
    p.waypoints[1].qd = Eigen::VectorXd::Constant(1, v1);
    p.waypoints[1].qdd = Eigen::VectorXd::Constant(1, a1);
    const double exact = time_optimal_motion({0.0, v0, a0}, {p.waypoints[1].q[0], v1, a1}, {V, A, J}).duration();
    const GridBound b = grid_bound(p, kDefaultGridSteps, solver_options("ipopt"));
    INFO(describe(p) << " qd " << v0 << " -> " << v1 << " qdd " << a0 << " -> " << a1 << ": exact " << exact
                     << " s, grid " << b.duration << " s (" << b.solver.status << ") " << b.infeasibility);
    REQUIRE(b.feasible);
    CHECK(b.duration >= exact * (1.0 - 1e-9));
    CHECK(b.duration <= exact * (1.0 + 1e-3));
    CHECK(limit_violation(b.trajectory, p) <= 1e-8);
  }
}

TEST_CASE("min-time through via points: 20 random problems never above the grid bound, within 0.1 % of the "
          "100-step bound", "[optimise][grid_bound]") {
  // 2-6 joints, 1-5 via points. The grid bound is started from the optimum, so a grid optimum below it shows a
  // descent the optimiser missed. At 100 steps per segment (the default grid) the bound is within 0.1 % of the
  // optimum; it is computed in CI for the 2- and 3-joint problems and problem 17 (9 of 20, a few seconds each;
  // 20 s in all) and for all 20 with TRAJAN_RANDOM_SCALE set; the others are held to the 30-step bound, which lies
  // 0.04-0.18 % above the optimum.
  // Measured against the 100-step bound: the closest -0.0032 %. Problem 17 (4 joints, 5 via points) has moved
  // between -0.002 % and +0.003 % with bit-level changes of the solver and of its starts: it is held to its 100-step
  // bound in CI too. The bound at 100 steps is held to 1e-6 above, as the 30-step one. The search starts from the
  // 20-step grid's optimum (optimiser.cc), an upper bound on its own result, and again from the 100-step grid about
  // its result where it ends on a blocked interval's edge (problem 10: 4.67969 -> 4.67967 s); the NLP alone (via
  // points at zero acceleration) ended 0.7-12 % above the bound.
  const bool full = std::getenv("TRAJAN_RANDOM_SCALE") != nullptr;
  double worst_above = -1.0;
  for (int c = 0; c < 20; ++c) {
    const int joints = 2 + c % 5, vias = 1 + (c / 4) % 5;
    const Problem p = random_via_problem(joints, vias, 700 + static_cast<unsigned>(c));
    const OptimisationResult r = optimise(p, solver_options("ipopt"));
    INFO("problem " << c << ", " << joints << " joints, " << vias << " vias: " << describe(p));
    REQUIRE(r.start_duration.has_value());
    const bool fine = full || joints <= 3 || c == 17;  // 17: the one whose basin moved above its bound (below)
    const GridBound b = grid_bound(p, fine ? kDefaultGridSteps : 30, solver_options("ipopt"), r.trajectory);
    INFO("optimum " << r.trajectory.duration() << " s, from " << *r.start_duration << " s at " << r.start
                    << "'s via states, grid (" << (fine ? 100 : 30) << " steps) " << b.duration << " s ("
                    << b.solver.status << ") " << b.infeasibility);
    REQUIRE(b.feasible);
    const double gap = r.trajectory.duration() / b.duration - 1.0;
    worst_above = std::max(worst_above, gap);
    CHECK(gap <= 1e-6);
    CHECK(gap >= (fine ? -1e-3 : -1e-2));
    CHECK((r.start == "the 20-step grid" || r.start == "the 100-step grid about the search's result"));
    CHECK(r.trajectory.duration() <= *r.start_duration);  // the exact total at the grid's via states
    CHECK(limit_violation(r.trajectory, p) <= 1e-6);
  }
  WARN("optimum against the grid bound: at most " << 100.0 * worst_above << " % above it");
}

TEST_CASE("grid bound under a real arm's limits: the Panda, jerk limits 500 times its acceleration limits",
          "[optimise][grid_bound]") {
  // Franka's published joint limits, through three postures. Ramps of A / J = 2 ms in segments of half a second: a
  // coarse grid's steps are far longer than any ramp. With the velocity kept below V - J h^2 / 8 at the nodes (the
  // former rows) the 20-step grid was infeasible (Ipopt: Infeasible_Problem_Detected after 2,927 iterations, 31 s;
  // the optimiser spent 17 s in it) and the 100-step bound lay 1.18 % above the optimum.
  Eigen::VectorXd a(7), b(7), c(7);
  a << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  b << 1.2, -0.3, 0.4, -1.8, 0.3, 1.9, 0.2;
  c << 2.0, 0.4, -0.2, -1.2, -0.4, 2.4, 1.2;
  Problem p = test::problem_through({a, b, c}, 1.0, 1.0, 1.0);
  p.limits.velocity << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61;
  p.limits.acceleration << 15, 7.5, 10, 12.5, 15, 20, 20;
  p.limits.jerk << 7500, 3750, 5000, 6250, 7500, 10000, 10000;
  const OptimisationResult r = optimise(p, solver_options("ipopt"));
  const double optimum = r.trajectory.duration();
  for (const int steps : {20, kDefaultGridSteps}) {
    const GridBound g = grid_bound(p, steps, solver_options("ipopt"));
    INFO(steps << " steps: " << g.duration << " s (" << g.solver.status << ", " << g.solver.iterations
                << " iterations) " << g.infeasibility << "; optimum " << optimum << " s");
    REQUIRE(g.solver.termination == Termination::kSuccess);
    REQUIRE(g.feasible);
    CHECK(g.duration >= optimum * (1.0 - 1e-6));
    // Measured: 2.5 % above the optimum at 20 steps, 0.32 % at 100 (the 2 ms ramps are what is left unresolved).
    CHECK(g.duration <= optimum * (steps == 20 ? 1.03 : 1.005));
  }
}

TEST_CASE("grid bound at coarse grids, jerk limits 10 to 1,000 times the acceleration limits: every solved grid "
          "within the limits at exact extrema, every rest-to-rest one solved",
          "[optimise][grid_bound]") {
  // 4-12 steps per segment, 1-4 joints, 0-2 via points; every other problem starts and ends in a random state that
  // can be held within the limits. The velocity rows are only sufficient, so a solved grid breaking a limit between
  // its nodes would show them wrong. A grid from a boundary state near the velocity limit with an acceleration
  // towards it can be infeasible (v0 + a0 h / 2 > V where the true peak v0 + a0^2 / (2 J) is not): 6 of the 30 here.
  // With the former rows (|v| <= V - J h^2 / 8 at the nodes) 54 of the 60 were infeasible.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.0, 1.0);
  int solved = 0;
  for (int c = 0; c < 60; ++c) {
    const int joints = 1 + c % 4, vias = c % 3, steps = 4 + c % 9;
    Problem p = random_via_problem(joints, std::max(vias, 1), 3000 + static_cast<unsigned>(c));
    if (vias == 0) p.waypoints.erase(p.waypoints.begin() + 1);
    for (int i = 0; i < joints; ++i) p.limits.jerk[i] = std::pow(10.0, 1.0 + 2.0 * r(rng)) * p.limits.acceleration[i];
    const bool moving_ends = c % 2 == 1;
    Eigen::VectorXd v0(joints), a0(joints), v1(joints), a1(joints);
    for (int i = 0; i < joints; ++i) {
      const double V = p.limits.velocity[i], A = p.limits.acceleration[i], J = p.limits.jerk[i];
      do {
        v0[i] = 0.8 * V * u(rng), a0[i] = A * u(rng);
      } while (std::abs(velocity_overshoot(v0[i], a0[i], J)) > V);
      do {
        v1[i] = 0.8 * V * u(rng), a1[i] = A * u(rng);
      } while (std::abs(velocity_overshoot(v1[i], -a1[i], J)) > V);
    }
    if (moving_ends) {
      p.waypoints.front().qd = v0, p.waypoints.front().qdd = a0;
      p.waypoints.back().qd = v1, p.waypoints.back().qdd = a1;
    }
    const GridBound g = grid_bound(p, steps, solver_options("ipopt"));
    INFO("case " << c << ", " << steps << " steps: " << describe(p) << (moving_ends ? "moving ends" : "at rest")
                 << ": " << g.solver.status << " " << g.duration << " s " << g.infeasibility);
    if (!moving_ends) REQUIRE(g.solver.termination == Termination::kSuccess);
    if (g.solver.termination != Termination::kSuccess) continue;
    ++solved;
    CHECK(g.feasible);
    CHECK(limit_violation(g.trajectory, p) <= 1e-8);
  }
  CHECK(solved >= 50);  // measured: 54
}

TEST_CASE("via-state search: ends no worse than its start, at a total its trajectory takes", "[optimise]") {
  // From the stopping states. Problem 10 of the bound test (2 joints, 3 via points) ended every search on a point
  // whose timed total tied the best but whose fixed-duration motions missed: the search returned an unreachable
  // result (infinite duration) from every start.
  for (const unsigned seed : {710U, 700U, 703U, 706U}) {
    const Problem p = random_via_problem(seed == 710U ? 2 : 3, seed == 710U ? 3 : 2, seed);
    const WaypointStates start = stopping_states(p);
    double before = 0.0;
    for (const double T : least_durations(p, start)) before += T;
    const ViaStateSearch s = search_via_states(p, {start}, solver_options("ipopt"));
    INFO(describe(p) << ": from " << before << " s to " << s.duration << " s in " << s.evaluations
                     << " evaluations");
    REQUIRE(std::isfinite(s.duration));
    CHECK(s.duration <= before);
    double exact = 0.0;
    for (const double T : least_durations(p, s.states)) exact += T;
    CHECK_THAT(exact, WithinRel(s.duration, 1e-12));
    CHECK_THAT(jerk_limited_trajectory(p, s.states).duration(), WithinRel(s.duration, 1e-9));
  }
}

// Polishes from the stopping states (at rest at every via point: far from the optimum) and checks that the total
// falls by more than `gain` (relative) and that the trajectory of the polished states takes it, within the limits.
ViaStatePolish check_polish_from_rest(const Problem& p, double gain) {
  const WaypointStates start = stopping_states(p);
  double before = 0.0;
  for (const double T : least_durations(p, start)) before += T;
  const ViaStatePolish polished = polish_via_states(p, start, solver_options("ipopt"));
  INFO(describe(p) << ": from " << before << " s to " << polished.duration << " s in " << polished.rounds
                   << " rounds");
  CHECK(polished.duration < before * (1.0 - gain));
  const PiecewisePolynomial t = jerk_limited_trajectory(p, polished.states);
  CHECK_THAT(t.duration(), WithinRel(polished.duration, 1e-9));
  CHECK(limit_violation(t, p) <= 1e-6);
  return polished;
}

TEST_CASE("min-time through 16 via points: the grid start and the search, never above the grid bound",
          "[optimise][grid_bound]") {
  // 4 joints through 16 via points (64 joint via states; the 20 problems above have at most 30), where the polish
  // goes window by window (via_state_polish.h). Measured: 26.39861 s from 26.4028 s at the 20-step grid's via
  // states, 0.065 % below the 30-step bound and 0.0054 % below the 100-step one (computed with TRAJAN_RANDOM_SCALE
  // set).
  const bool full = std::getenv("TRAJAN_RANDOM_SCALE") != nullptr;
  const Problem p = random_via_problem(4, 16, 1000);
  const OptimisationResult r = optimise(p, solver_options("ipopt"));
  REQUIRE(r.solver.termination == Termination::kSuccess);
  REQUIRE(r.start_duration.has_value());
  const GridBound b = grid_bound(p, full ? kDefaultGridSteps : 30, solver_options("ipopt"), r.trajectory);
  INFO("optimum " << r.trajectory.duration() << " s, from " << *r.start_duration << " s at " << r.start
                  << "'s via states (" << r.solver.status << "), grid " << b.duration << " s (" << b.solver.status
                  << ") " << b.infeasibility);
  REQUIRE(b.feasible);
  const double gap = r.trajectory.duration() / b.duration - 1.0;
  CHECK(gap <= 1e-6);
  CHECK(gap >= (full ? -1e-3 : -1e-2));
  CHECK(r.trajectory.duration() < *r.start_duration);
  CHECK(limit_violation(r.trajectory, p) <= 1e-6);
  WARN("optimum " << r.trajectory.duration() << " s, from " << *r.start_duration << " s at " << r.start
                  << "'s via states, " << 100.0 * gap << " % against the grid bound");
}

TEST_CASE("via-state polish: never raises the exact total, which the trajectory then takes", "[optimise]") {
  for (int c = 0; c < 5; ++c) {
    const Problem p = random_via_problem(2 + c, 1 + c % 3, 900 + static_cast<unsigned>(c));
    CHECK(check_polish_from_rest(p, 0.0).rounds >= 1);
  }
}

TEST_CASE("via-state polish by windows: many via points (240 via variables, above what one NLP takes) polished, "
          "never raised", "[optimise]") {
  // Windows of 3 via points moved along the problem (via_state_polish.h).
  for (const auto& [joints, vias] : {std::pair{6, 20}, std::pair{3, 6}}) {
    const Problem p = random_via_problem(joints, vias, 950 + static_cast<unsigned>(vias));
    CHECK(check_polish_from_rest(p, 1e-3).rounds >= vias - 2);  // every window at least once
  }
}

TEST_CASE("min-time between two waypoints: 10,000 random single-joint state-to-state problems at the analytic "
          "optimum", "[optimise]") {
  // Nonzero qd and qdd at both ends; optimise() takes the jerk-limited solver's synchronised optimum there.
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0), positive(0.5, 2.0);
  int cases = 0;
  while (cases < 10000) {
    const double V = 2.0 * positive(rng), A = 4.0 * positive(rng), J = 20.0 * positive(rng);
    const MotionState from{0.0, V * u(rng), A * u(rng)}, to{3.0 * u(rng), V * u(rng), A * u(rng)};
    if (std::abs(velocity_overshoot(from.velocity, from.acceleration, J)) > V ||
        std::abs(velocity_overshoot(to.velocity, -to.acceleration, J)) > V) {
      continue;
    }
    Problem p = one_joint(from.position, to.position, V, A, J);
    p.waypoints[0].qd = Eigen::VectorXd::Constant(1, from.velocity);
    p.waypoints[0].qdd = Eigen::VectorXd::Constant(1, from.acceleration);
    p.waypoints[1].qd = Eigen::VectorXd::Constant(1, to.velocity);
    p.waypoints[1].qdd = Eigen::VectorXd::Constant(1, to.acceleration);
    const double optimum = time_optimal_motion(from, to, {V, A, J}).duration();
    const OptimisationResult r = optimise(p, solver_options("ipopt"));
    INFO(describe(p) << " qd " << from.velocity << " -> " << to.velocity << " qdd " << from.acceleration << " -> "
                     << to.acceleration);
    REQUIRE(r.analytic);
    REQUIRE_THAT(r.trajectory.duration(), WithinRel(optimum, 1e-6));
    ++cases;
  }
}

TEST_CASE("structure of the optimum: the slowest joint and the limits each joint reaches", "[optimise]") {
  // Joint 1 moves 3 rad from rest to rest: its time optimum cruises at V, so it reaches all three limits and is the
  // slowest; joint 2 moves 0.01 rad in the same time, far from the velocity and acceleration limits (its slowed
  // profile still changes its velocity at full jerk).
  const Problem p = test::problem_through({Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(3.0, 0.01)}, 1.0, 2.0, 10.0);
  const OptimisationResult r = optimise(p, solver_options("ipopt"));
  const std::vector<SegmentLimits> s = active_limits(r.trajectory, p);
  REQUIRE(s.size() == 1);
  CHECK_THAT(s[0].duration, WithinRel(r.trajectory.duration(), 1e-12));
  CHECK(s[0].slowest_joint == 0);
  CHECK(s[0].reached[0] == std::array<bool, 3>{true, true, true});
  CHECK_FALSE(s[0].reached[1][0]);
  CHECK_FALSE(s[0].reached[1][1]);
}

TEST_CASE("grid bound between waypoints 1e-7 rad apart: a grid that moves only by its integration rows' residuals "
          "is no bound", "[optimise][grid_bound]") {
  // Found by a random search of --verify: Ipopt's 100-step optimum reached these waypoints in 3.06e-9 s, its steps
  // each starting on its node's state and the positions carried by the rows' residuals alone; the optimum (the
  // exact search through exact motions) takes 0.039 s.
  Problem p;
  p.limits.velocity = Eigen::Vector<double, 5>(8.7297648015559464, 9.7678641491025413, 5.3083560345666436,
                                               6.4563827195391079, 3.5020695651155136);
  p.limits.acceleration = Eigen::Vector<double, 5>(14.059383207656078, 21.970766089798403, 39.490594982551521,
                                                   17.498468195080907, 28.256991654945562);
  p.limits.jerk = Eigen::Vector<double, 5>(0.66369700389879516, 0.31833075458317045, 0.74434322979668532,
                                           0.33551036313178301, 0.29446926289476633);
  for (const Eigen::Vector<double, 5>& q :
       {Eigen::Vector<double, 5>(0.098889538574800748, 0.077550617451275949, -0.094268889010892448,
                                 0.033013785413046073, -0.094648070094106543),
        Eigen::Vector<double, 5>(0.098889600400332137, 0.07755066805105866, -0.094268904207327156,
                                 0.033013687939609952, -0.094648006121435133),
        Eigen::Vector<double, 5>(0.098889559601565369, 0.077550637663580932, -0.094268985758798871,
                                 0.033013777202610312, -0.094647989867356272),
        Eigen::Vector<double, 5>(0.098889538573744509, 0.07755066532458417, -0.094268952093135433,
                                 0.033013837349819337, -0.094647988785298759)}) {
    p.waypoints.push_back({q, std::nullopt, std::nullopt, std::nullopt});
  }
  const OptimisationResult r = optimise(p, solver_options("ipopt"));
  REQUIRE(r.solver.termination == Termination::kSuccess);
  CHECK(r.trajectory.duration() > 0.03);
  const GridBound bound = grid_bound(p, kDefaultGridSteps, solver_options("ipopt"));
  INFO("bound " << bound.duration << " s, " << bound.infeasibility);
  CHECK((!bound.feasible || bound.duration >= r.trajectory.duration() * (1.0 - 1e-3)));
  if (!bound.feasible) CHECK_THAT(bound.infeasibility, Catch::Matchers::Contains("jumps by"));
}

// (The name's colon stays early: Catch 2.13 indents a wrapped name to its colon and loops forever past 80 columns.)
TEST_CASE("min-time at extreme scale: the search from the bound's via states ends below the bound (jerk limits 1e-3 "
          "of the accelerations, moving ends)", "[optimise][grid_bound]") {
  // Found by a random search of --verify (its flow, here without the CLI): seed 100024 of the class below, 3 joints,
  // 2 via points, ramps A/J of 800-1,400 s in a 98-s motion. The restart from the 100-step bound's via states ended
  // 0.036 % above the bound while synchronisation moved common durations that lay a rounding error above a joint's
  // blocked-interval start to the interval's end (BlockedIntervals::blocks); now 0.0054 % below it.
  const Problem p = test::random_moving_ends_problem(100024);
  const auto [r, bound, plain] = optimise_and_verify(p);
  INFO("search " << plain << " s, from the bound's via states " << r.trajectory.duration() << " s, bound "
                 << bound.duration << " s");
  CHECK(r.trajectory.duration() <= bound.duration * (1.0 + 1e-6));
  CHECK(r.trajectory.duration() >= bound.duration * (1.0 - 1e-3));
  CHECK(limit_violation(r.trajectory, p) <= 1e-6);
}

TEST_CASE("min-time at extreme scale: random problems with moving ends end below the 100-step bound under "
          "--verify's flow, within 0.1 % of it without", "[optimise][grid_bound]") {
  // Jerk-dominated motions of 30-214 s (random_moving_ends_problem). The plain search ended above the bound on 87 of
  // the 150 seeds 100000-100149 (up to 0.126 %), on 6 of the first 12; since it searches again from a fine grid where
  // it ends on a blocked interval's edge, and polishes in units of the holdable accelerations with via states that
  // can be reached as well as left, on 2 (100085 by 0.0054 %, 100049 by 0.0005 %: README, Known limits); without the
  // fine grid on 84. The
  // restart from the bound's via states ended above it on 20 of them while synchronisation skipped durations a
  // rounding error inside blocked intervals, and on none since. 12 seeds in CI (about 17 s), all 150 with
  // TRAJAN_RANDOM_SCALE set.
  const int count = std::getenv("TRAJAN_RANDOM_SCALE") != nullptr ? 150 : 12;
  for (unsigned seed = 100000; seed < 100000U + static_cast<unsigned>(count); ++seed) {
    const Problem p = test::random_moving_ends_problem(seed);
    INFO("seed " << seed << ": " << describe(p));
    const auto [r, bound, plain] = optimise_and_verify(p);
    INFO("search " << plain << " s, after the restart " << r.trajectory.duration() << " s, bound " << bound.duration
                   << " s");
    CHECK(plain <= bound.duration * (1.0 + 1e-3));
    CHECK(r.trajectory.duration() <= bound.duration * (1.0 + 1e-6));
    CHECK(r.trajectory.duration() >= bound.duration * (1.0 - 1e-3));
    CHECK(limit_violation(r.trajectory, p) <= 1e-6);
  }
}

TEST_CASE("min-time at extreme scale: a search ending on a blocked interval's edge searches again from the fine "
          "grid about its result", "[optimise][grid_bound]") {
  // 3 joints, 2 via points, jerk limits a thousandth of the accelerations (random_moving_ends_problem(100132)). The
  // search from the 20-step grid and its polish end where a segment's duration is the start of a joint's blocked
  // interval: there that joint's fastest motion family ends, a via state moved by a rounding error can lengthen the
  // segment by its interval, and the search stays 0.112 % above the 100-step bound (118.3252 s). From the 100-step
  // grid about it the search moves along that edge and ends below the bound.
  const Problem p = test::random_moving_ends_problem(100132);
  const auto [r, bound] = optimise_against_bound(p, false);
  INFO(r.edge_restart << "; result " << r.trajectory.duration() << " s from " << r.start << ", bound "
                      << bound.duration << " s");
  CHECK_THAT(r.edge_restart, Catch::Matchers::StartsWith("the 100-step grid about its result, by trajan's interior"));
  CHECK(r.start == "the 100-step grid about the search's result");
  CHECK(r.trajectory.duration() <= bound.duration * (1.0 + 1e-6));
  CHECK(limit_violation(r.trajectory, p) <= 1e-6);
}

TEST_CASE("via-state polish: trust region and slopes in units of the holdable acceleration, min(A, sqrt(2 J V))",
          "[optimise]") {
  // The holdable acceleration is the largest |a| of a via state within the limits: at it, at zero velocity, the
  // velocity the ramp to zero adds (or the one it was reached from) ends on V, and 1e-6 more ends beyond it.
  std::mt19937 rng(140);
  std::uniform_real_distribution<double> log_ratio(-4.0, 2.0), scale(0.5, 2.0);
  for (int c = 0; c < 200; ++c) {
    const double V = scale(rng), A = scale(rng), J = A * std::pow(10.0, log_ratio(rng));
    Problem p = one_joint(0.0, 1.0, V, A, J);
    const double h = holdable_acceleration(p, 0);
    INFO("V " << V << " A " << A << " J " << J << ": holdable " << h);
    CHECK(h <= A);
    if (h < A) {
      CHECK_THAT(velocity_overshoot(0.0, h, J), WithinRel(V, 1e-12));
      CHECK_THAT(velocity_overshoot(0.0, -h, J), WithinRel(-V, 1e-12));
      CHECK(velocity_overshoot(0.0, h * (1.0 + 1e-6), J) > V);
    } else {
      CHECK(velocity_overshoot(0.0, A, J) <= V);
    }
  }
  // 2 joints, 1 via point, jerk limits 1e-3 of the accelerations (random_moving_ends_problem(100140)): holdable
  // accelerations 0.14 and 0.09 where A is 3.6 and 3.0. With the trust region and difference steps in units of A the
  // polish made no step from a state 0.0047 % above the 100-step bound, though the exact total falls all the way
  // along the line to the bound's via states; in units of the holdable acceleration the search ends below the bound.
  const auto [r, bound] = optimise_against_bound(test::random_moving_ends_problem(100140), false);
  INFO("result " << r.trajectory.duration() << " s, bound " << bound.duration << " s");
  CHECK(r.trajectory.duration() <= bound.duration * (1.0 + 1e-6));
}

TEST_CASE("via-state polish: via states that can be reached as well as left, |v +- a|a| / (2J)| <= V",
          "[optimise][grid_bound]") {
  // 6 joints, 3 via points (random_via_problem seed 864). The polish's NLP holds the velocity after a via point,
  // v + a|a| / (2J), within the limit: its optimum, 0.019 % lower, put joint 3 at via point 2 where the segment
  // before could not reach it (the velocity it came from, v - a|a| / (2J), beyond -V), so it was discarded and the
  // search ended 0.014 % above the 100-step bound. With that acceleration lowered onto |v| + a^2 / (2J) <= V it
  // ends below the bound.
  const Problem p = random_via_problem(6, 3, 864);
  const auto [r, bound] = optimise_against_bound(p, true);
  INFO("result " << r.trajectory.duration() << " s, bound " << bound.duration << " s");
  CHECK(r.trajectory.duration() <= bound.duration * (1.0 + 1e-6));
  CHECK(limit_violation(r.trajectory, p) <= 1e-6);
}

TEST_CASE("via-state search: a segment's duration within 1e-4 below a joint's blocked interval ends on its edge",
          "[optimise]") {
  // One joint over one segment, random boundary states until its durations have a blocked interval; the segment's
  // duration set at, just below and 1e-3 below that interval's start.
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int found = 0;
  for (int c = 0; c < 2000 && found < 20; ++c) {
    Problem p = one_joint(0.0, 2.0 * u(rng), 2.0, 4.0, 20.0);
    const double v0 = 0.9 * 2.0 * u(rng), v1 = 0.9 * 2.0 * u(rng), a0 = 0.3 * 4.0 * u(rng), a1 = 0.3 * 4.0 * u(rng);
    p.waypoints[0].qd = Eigen::VectorXd::Constant(1, v0);
    p.waypoints[0].qdd = Eigen::VectorXd::Constant(1, a0);
    p.waypoints[1].qd = Eigen::VectorXd::Constant(1, v1);
    p.waypoints[1].qdd = Eigen::VectorXd::Constant(1, a1);
    JointTiming timing;
    try {
      timing = plan_joint_motion({0.0, v0, a0}, {p.waypoints[1].q[0], v1, a1}, {2.0, 4.0, 20.0});
    } catch (const InvalidInput&) {
      continue;  // a boundary state beyond what the limits can hold
    }
    if (timing.blocked.count == 0) continue;
    ++found;
    const double start = timing.blocked.interval[0][0];
    WaypointStates states{{start}, Eigen::MatrixXd(2, 1), Eigen::MatrixXd(2, 1)};
    states.velocity << v0, v1;
    states.acceleration << a0, a1;
    INFO(describe(p) << ": blocked from " << start << " s");
    CHECK(ends_at_blocked_edge(p, states));
    states.durations[0] = start / (1.0 + 0.5e-4);
    CHECK(ends_at_blocked_edge(p, states));
    states.durations[0] = start * (1.0 - 1e-3);
    CHECK_FALSE(ends_at_blocked_edge(p, states));
  }
  CHECK(found == 20);
}

TEST_CASE("grid bound: bad input", "[optimise][grid_bound]") {
  const Problem p = random_via_problem(2, 1, 3);
  CHECK_THROWS_AS(grid_bound(p, 0, solver_options("ipopt")), InvalidInput);
}

}  // namespace
}  // namespace trajan::optimise
