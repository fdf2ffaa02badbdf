#include "trajan/optimise/optimiser.h"

#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "support/random_problems.h"
#include "support/trajectory_checks.h"
#include "trajan/core/error.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/optimise/min_time.h"
#include "trajan/optimise/nlp.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/double_s.h"
#include "trajan/profiles/jerk_limited_motion.h"

namespace trajan::optimise {
namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

Problem make_problem(const std::vector<Eigen::VectorXd>& q, double vmax, double amax, double jmax) {
  return test::problem_through(q, vmax, amax, jmax);
}

Problem random_problem(int joints, int vias, unsigned seed) { return test::random_via_problem(joints, vias, seed); }

using test::describe;

// Empty when t meets what every optimised trajectory promises: limits at exact extrema within 1e-6 relative,
// waypoints at breaks in order, boundary states.
std::string check_promises(const PiecewisePolynomial& t, const Problem& p) {
  const TrajectorySummary s = summarise(t, p.limits, p.start_acceleration(), p.goal_acceleration());
  if (s.max_violation > 1e-6) return "limit exceeded by " + std::to_string(s.max_violation);
  try {
    (void)states_along(t, p);
  } catch (const std::logic_error& e) {
    return e.what();
  }
  std::string m = test::check_state(t, t.start_time(), 1, p.start_velocity(), 1e-7, "start velocity");
  if (m.empty()) m = test::check_state(t, t.end_time(), 1, p.goal_velocity(), 1e-7, "goal velocity");
  if (m.empty()) m = test::check_state(t, t.start_time(), 2, p.start_acceleration(), 1e-7, "start acceleration");
  if (m.empty()) m = test::check_state(t, t.end_time(), 2, p.goal_acceleration(), 1e-7, "goal acceleration");
  return m;
}

// The min-time NLP itself on one segment (optimise() takes the analytic optimum there), from the stopping seed.
double nlp_min_time(const Problem& p, const char* solver) {
  const std::unique_ptr<Nlp> nlp = min_time_nlp(p, stopping_states(p));
  const NlpResult r = solve(*nlp, solver_options(solver));
  REQUIRE(r.termination == Termination::kSuccess);
  return min_time_trajectory(*nlp, r.x).duration();
}

TEST_CASE("min-time, one joint rest to rest: the closed-form double-S duration within 1e-6, analytic and by the NLP",
          "[optimise]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.2, 5.0);
  for (int n = 0; n < 20; ++n) {
    const double h = (n % 2 ? -1.0 : 1.0) * u(rng), V = u(rng), A = u(rng), J = u(rng);
    const Problem p = make_problem({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, h)}, V, A, J);
    const OptimisationResult r = optimise(p, solver_options("ipopt"));
    INFO("h = " << h << " V = " << V << " A = " << A << " J = " << J << ": " << r.solver.status);
    REQUIRE(r.solver.termination == Termination::kSuccess);
    CHECK(r.analytic);
    const double closed_form = plan_double_s({0.0, h, 0.0, 0.0, V, A, J}).duration();
    CHECK_THAT(r.trajectory.duration(), WithinRel(closed_form, 1e-9));
    CHECK_THAT(nlp_min_time(p, "ipopt"), WithinRel(closed_form, 1e-6));
    CHECK(check_promises(r.trajectory, p).empty());
  }
}

TEST_CASE("min-time between two waypoints: every joint's state-to-state optimum, synchronised (issue 14's cases)",
          "[optimise]") {
  // One joint with nonzero qd and qdd at both ends, where the NLP's cruise-family transcription stopped 1.07 to 10.5
  // times above the optimum; and three joints, finishing together at the slowest joint's optimum.
  Problem p = make_problem({Eigen::VectorXd::Constant(1, 0.0910409828044), Eigen::VectorXd::Constant(1, 3.83508906507)},
                           2.74663859644, 0.475415692059, 33.1821397544);
  p.waypoints[0].qd = Eigen::VectorXd::Constant(1, 2.43292048954);
  p.waypoints[1].qd = Eigen::VectorXd::Constant(1, 1.9947263604);
  OptimisationResult r = optimise(p, solver_options("ipopt"));
  CHECK(r.analytic);
  CHECK_THAT(r.trajectory.duration(), WithinAbs(1.60158, 5e-6));
  p.waypoints[0].qdd = Eigen::VectorXd::Constant(1, 0.3);
  p.waypoints[1].qdd = Eigen::VectorXd::Constant(1, -0.2);
  r = optimise(p, solver_options("ipopt"));
  CHECK(check_promises(r.trajectory, p).empty());
  CHECK_THAT(r.trajectory.duration(),
             WithinRel(time_optimal_motion({0.0910409828044, 2.43292048954, 0.3}, {3.83508906507, 1.9947263604, -0.2},
                                           {2.74663859644, 0.475415692059, 33.1821397544})
                           .duration(),
                       1e-12));
  Problem three = make_problem({Eigen::Vector3d(0.0, 0.5, -0.2), Eigen::Vector3d(1.0, -0.4, 0.3)}, 1.0, 2.0, 10.0);
  three.waypoints[0].qd = Eigen::Vector3d(0.3, -0.2, 0.0);
  three.waypoints[1].qdd = Eigen::Vector3d(0.0, 0.5, -0.5);
  r = optimise(three, solver_options("nlopt"));
  CHECK(check_promises(r.trajectory, three).empty());
  double slowest = 0.0;
  for (int i = 0; i < 3; ++i) {
    slowest = std::max(slowest, time_optimal_motion({three.waypoints[0].q[i], (*three.waypoints[0].qd)[i], 0.0},
                                                    {three.waypoints[1].q[i], 0.0, (*three.waypoints[1].qdd)[i]},
                                                    {1.0, 2.0, 10.0})
                                    .duration());
  }
  CHECK(r.trajectory.duration() >= slowest * (1 - 1e-12));
  CHECK(r.trajectory.duration() <= r.seed_objective * (1 + 1e-12));
}

TEST_CASE("min-time, Biagiotti Ex 3.11 and 3.12: the time optimum within 1e-4 s, analytic (the seed: the book's "
          "double-S) and by the NLP", "[optimise]") {
  struct Case {
    double v0, book, optimum;
  };
  for (const Case c : {Case{7.0, 1.9384, 1.7804}, Case{7.5, 2.6667, 1.7542}}) {
    for (const char* solver : {"ipopt", "nlopt"}) {
      Problem p = make_problem({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 10.0)}, 10.0, 10.0, 30.0);
      p.waypoints.front().qd = Eigen::VectorXd::Constant(1, c.v0);
      const OptimisationResult r = optimise(p, solver_options(solver));
      INFO("v0 = " << c.v0 << " " << solver << ": " << r.solver.status);
      REQUIRE(r.solver.termination == Termination::kSuccess);
      CHECK_THAT(r.seed_objective, WithinAbs(c.book, 1e-4));
      CHECK_THAT(r.trajectory.duration(), WithinAbs(c.optimum, 1e-4));
      CHECK_THAT(nlp_min_time(p, solver), WithinAbs(c.optimum, 1e-4));
      CHECK(check_promises(r.trajectory, p).empty());
      // No overshoot of q1 (the optimum quoted is the one without).
      CHECK(r.trajectory.peak_abs(0)[0].value <= 10.0 + 1e-9);
    }
  }
}

TEST_CASE("min-time through via points: no longer than the seed, every promise kept, the grid start and NLopt's NLP "
          "start agree within 1e-3", "[optimise]") {
  // With "ipopt" the search starts from the 20-step grid (trajan's interior point); with NLopt named its NLP starts
  // it first, then the grid, the better kept (optimiser.cc).
  struct Size {
    int joints, vias;
  };
  unsigned seed = 100;
  for (const Size size : {Size{2, 2}, Size{3, 3}, Size{4, 2}, Size{6, 1}, Size{2, 5}}) {
    const Problem p = random_problem(size.joints, size.vias, seed++);
    INFO(size.joints << " joints, " << size.vias << " vias: " << describe(p));
    const OptimisationResult ipopt = optimise(p, solver_options("ipopt"));
    const OptimisationResult nlopt = optimise(p, solver_options("nlopt"));
    INFO("ipopt " << ipopt.solver.status << " " << ipopt.trajectory.duration() << ", nlopt " << nlopt.solver.status
                  << " " << nlopt.trajectory.duration() << ", seed " << ipopt.seed_objective);
    REQUIRE(ipopt.solver.termination == Termination::kSuccess);
    REQUIRE(nlopt.solver.termination == Termination::kSuccess);
    CHECK(ipopt.trajectory.duration() <= ipopt.seed_objective * (1 + 1e-9));
    CHECK(ipopt.trajectory.duration() < 0.97 * ipopt.seed_objective);  // passing the vias without stopping pays
    CHECK(check_promises(ipopt.trajectory, p).empty());
    CHECK(check_promises(nlopt.trajectory, p).empty());
    CHECK_THAT(nlopt.trajectory.duration(), WithinRel(ipopt.trajectory.duration(), 1e-3));
    CHECK(ipopt.solved_by == "trajan's interior point (the 20-step grid start)");
    CHECK(ipopt.start == "the 20-step grid");
    CHECK(nlopt.solved_by == "nlopt:slsqp");
    CHECK_THAT(nlopt.solver.status, Catch::Matchers::StartsWith("NLOPT_"));
    CHECK((nlopt.start == "the NLP" || nlopt.start == "the 20-step grid"));
    CHECK(nlopt.trajectory.duration() <= *nlopt.start_duration * (1.0 + 1e-9));
  }
}

TEST_CASE("min-time through via points: where neither the grid start nor the NLP converges the search starts from "
          "the seed, the NLP's status named", "[optimise]") {
  // The iteration limit holds for the grid start too (it needs 20-68), so the NLP is tried; its iterate misses the
  // via points, and taken as the search's start it raised an internal error.
  const Problem p = random_problem(6, 2, 11);
  const OptimisationResult solved = optimise(p, solver_options("ipopt"));
  for (const int iterations : {1, 5}) {
    NlpOptions options = solver_options("ipopt");
    options.max_iterations = iterations;
    INFO(iterations << " iterations: " << describe(p));
    const OptimisationResult r = optimise(p, options);
    REQUIRE(r.solver.termination == Termination::kSuccess);
    CHECK_THAT(r.solver.status, Catch::Matchers::StartsWith("Maximum_Iterations_Exceeded in the NLP"));
    CHECK(r.solver.iterations == iterations);
    CHECK(r.start == "the seed");
    CHECK(r.solved_by == "ipopt");
    CHECK(r.search_evaluations > 0);
    CHECK(check_promises(r.trajectory, p).empty());
    CHECK(r.trajectory.duration() < r.seed_objective);
    CHECK_THAT(r.trajectory.duration(), WithinRel(solved.trajectory.duration(), 1e-3));
  }
}

// A problem from its limits and waypoint rows, as the random search that found it printed them.
Problem problem_of(const std::vector<double>& V, const std::vector<double>& A, const std::vector<double>& J,
                   const std::vector<std::vector<double>>& q) {
  const auto vector = [](const std::vector<double>& x) {
    return Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  };
  Problem p;
  p.limits = {vector(V), vector(A), vector(J)};
  for (const std::vector<double>& row : q) {
    p.waypoints.push_back({vector(row), std::nullopt, std::nullopt, std::nullopt});
  }
  return p;
}

TEST_CASE("min-time through via points: problems at extreme scales, found by a random search over them",
          "[optimise]") {
  // Each raised an internal error or ended without a result: Ipopt's restoration failing (J / A = 0.012, 4,329 s),
  // two equal breaks where a 1e-13 s phase was appended at 6,924 s, and acceleration steps of 3e-9 at the breaks of
  // a 9,800 s motion under J / A = 1e5 (the jerk times the rounding of the break times).
  struct Case {
    const char* name;
    Problem problem;
  };
  std::vector<Case> cases;
  cases.push_back({"restoration failed",
                   problem_of({0.01161864743163748}, {5.9053809139955771}, {0.07104348986083002},
                              {{-22.606573568145819}, {-13.470303058018533}, {6.6103605999980344},
                               {27.680998637046827}})});
  cases.push_back(
      {"equal breaks",
       problem_of({0.016083250418320195, 0.021842366569084851, 0.042588723226015271, 0.027053030005479702,
                   0.012905499526730578},
                  {0.022571727309491269, 0.0062107320826742824, 0.019399431691974951, 0.01836631207265349,
                   0.006827489773965089},
                  {109.85018966183527, 78.780038081277311, 68.83172409326869, 99.779380058753944, 50.852938724183844},
                  {{0, 39.563010930193727, 25.996047512892392, -15.671805642419605, -21.989432569406173},
                   {0, -36.610568645866124, 34.375782156452182, -37.535820385605753, 24.333284793585808},
                   {0, 21.69757114899889, -29.157474660081004, 52.675176282698679, 8.7836828103007818},
                   {0, -49.744362063918068, -27.612328246718018, -40.731192353252347, 2.7308300901034248}})});
  Problem steps = problem_of(
      {17.245919414105874, 13.385361784707641, 17.419852448508081, 39.055713655081874, 27.769366578786713},
      {0.0086995677172585252, 0.0155396019054113, 0.0249361858382008, 0.0090494804665727686, 0.0085254900801465267},
      {775.81446071214509, 1626.7281584414836, 1118.4540356940224, 1596.2695720274367, 1643.8061905234181},
      {{3.9338711825258987, 4.089148188859892, -3.0602886486875001, -4.558599003849686, 5.3452499312035489},
       {-0.48131903348829375, -5.5726964851776053, 1.4946634250952247, -3.6445512774583038, 1.650516433621747},
       {2.9010666819802498, 4.4706214764892165, -1.3250435365730073, 5.077714154517313, 3.6058501794273616},
       {0.54839079793945311, 4.7067990209268711, 5.2984610181940219, 3.0482100504541245, -3.8624657436600827},
       {3.0772898216851332, 1.9939176011984892, -0.31666141688131233, 4.6640453669461266, 5.3431631519820613}});
  Eigen::VectorXd via(5);
  via << 7.5783924904894953, -0.38512608966756434, -0.56953483994129028, -18.208418668306646, -11.905529826360223;
  steps.waypoints[1].qd = via;
  cases.push_back({"acceleration steps of rounding", steps});
  // The search drove a joint's via states onto the edge of what one ramp reaches, consistent to 1e-11, where the
  // solver found no profile (its internal error ended the optimisation); such a candidate now counts as unreachable.
  Problem edge = problem_of(
      {1.403238420818, 1.3920795031645519, 0.91014534424161853, 1.6951137428368384},
      {1.0651422795660768, 2.0815058423370054, 1.7649921996246667, 0.72057310808401698},
      {0.074271614395024194, 0.043842044885186726, 0.080735310695986717, 0.082130094621788552},
      {{-0.0059120187154373489, 0.0026721149883345767, 0.0094417694725941661, -0.013586463235401983},
       {-0.005274523004754908, 0.011025216433896654, 0.00099300994038138603, -0.0096195318751252784},
       {0.0026389337906599412, -0.017955008937000257, -0.015302496508046539, 0.013599140493935723},
       {-0.0031261406043956936, -0.0089551724932217074, -0.0017928068955203609, 0.0073760010819165682},
       {0.009829871758233381, -0.0069378146935696388, 0.0013040964483646352, -0.0049886148416037656},
       {0.0050013671380974602, 0.014076520445310065, 0.019606867083039665, 0.0053724294470701489}});
  Eigen::VectorXd edge_via(4);
  edge_via << -0.16689865648464242, 0.65531184745376991, 0.0083892271510248115, -0.65921355854618979;
  edge.waypoints[1].qd = edge_via;
  cases.push_back({"via states on the edge of one ramp", edge});
  // 951 rad out and back for waypoints within 5 rad: the seed grid's start met its goal within 1e-9 of the distance
  // travelled, not of the goal's position (an internal error).
  Problem excursion = problem_of(
      {9.7874140587687695, 12.789938506711065, 9.1534139220944688},
      {0.02086479737248936, 0.039654804188724087, 0.040604922055479047},
      {414.20749220754459, 1517.2320140943211, 616.7819089145886},
      {{-4.9709712592682145, -4.3922020979226515, -0.24120937195740319},
       {2.9403627616017909, -4.7086721837606271, 0.33824605223318022},
       {1.6137238786019239, 2.8056235945644494, 1.5019854089961067}});
  excursion.waypoints[0].qd = Eigen::Vector3d(0.16571072386718366, 8.8635753923601719, 7.0854635389256453);
  excursion.waypoints[0].qdd = Eigen::Vector3d(0.0042494218463607928, 0.018935434156623812, 0.017626387777824611);
  excursion.waypoints[2].qd = Eigen::Vector3d(3.7551245963782365, 4.772671701893195, 2.4661397777017946);
  excursion.waypoints[2].qdd = Eigen::Vector3d(-0.0017385971660937032, -0.0027401203898438429, 0.00038319793841633205);
  cases.push_back({"a long excursion", excursion});
  // Long excursions between waypoints within 0.03 rad. Here a 14 ms segment of the 20-step grid start (25.2154 s)
  // has a common duration in a joint's blocked interval, the next feasible one 13.7 s: the exact search from its via
  // states ended at 28.27 s, above the seed (27.845 s), and from the seed's at 25.958 s; the grid's own trajectory
  // is the result.
  Problem blocked = problem_of({0.99559406779990922, 2.2347217270037607}, {0.61647888240411641, 0.97740942722044188},
                               {0.13387243624004072, 0.12014909283880273},
                               {{0.01071627088046136, -0.00039905616850216915},
                                {0.01000243498946576, 0.016550889935517479},
                                {0.010039877583192337, -0.0066570443587424715},
                                {0.013906353866378155, -0.0070661871964647635},
                                {-0.017440792118844438, -0.0021447389821853415}});
  blocked.waypoints[0].qd = Eigen::Vector2d(-0.55044298685954263, -1.488569627670969);
  blocked.waypoints[0].qdd = Eigen::Vector2d(0.070490062366490913, 0.086464193883456664);
  blocked.waypoints[4].qd = Eigen::Vector2d(-0.88193118658159064, 1.5364943008662506);
  blocked.waypoints[4].qdd = Eigen::Vector2d(0.080750375856743495, 0.2591521136277013);
  cases.push_back({"a grid start whose durations the exact motions cannot take", blocked});
  // Here the grid start itself lies above the seed (551.9 s against 538.0 s): the search starts from the seed too.
  Problem above = problem_of(
      {117.94515698630885, 109.43708987790194, 133.23762450741899, 52.257000798233449, 57.64481750367699,
       144.78631220159644},
      {1.5654739443977115, 2.136957810417063, 0.96893234978412968, 2.7332151293724323, 1.9829980039553003,
       1.4667122000126007},
      {0.1180429146447141, 0.072609719868123618, 0.12135333927069, 0.09025851719465916, 0.10456888284900702,
       0.10458721844948175},
      {{-0.02150091248168071, -0.018035346882953759, 0.021119789678925451, -0.009275158627268151,
        0.027087563916011456, 0.0053705390226139451},
       {-0.016817640847099097, 0.022142384493605272, -0.0056136225989490062, -0.0040985641017956273,
        0.0026508018319770965, 0.01505403565665126},
       {-0.0088238474072910075, -0.0040081576697052748, -0.0025671570461855628, -0.014873352698468944,
        0.029268681280689629, -0.015058200439734238},
       {0.026935855494615583, 0.012638472427458356, -0.014931639817567861, -0.022366023730810217,
        0.021442858261644285, -0.0070978742214604425}});
  Eigen::VectorXd v0(6), a0(6), v3(6), a3(6);
  v0 << 59.872541294425758, -14.296365394757553, 69.88357122444107, 32.500204629233878, -35.834714749807333,
      89.943662055462369;
  a0 << -0.59537791762088421, -0.057198158034145283, 0.36445942192487224, -1.1435051556598512, 0.5480389143410711,
      0.38370387403417328;
  v3 << -103.33400248127903, -37.000814908721232, 129.69486407518224, -28.613064007809111, -18.177483375975996,
      43.684792144830034;
  a3 << 0.78166628653732262, 0.84597394248712887, -0.12873442498325485, 1.1124071879702833, -0.891373268317181,
      -0.20495313100574136;
  above.waypoints[0].qd = v0;
  above.waypoints[0].qdd = a0;
  above.waypoints[3].qd = v3;
  above.waypoints[3].qdd = a3;
  cases.push_back({"a grid start above the seed", above});
  for (const Case& c : cases) {
    INFO(c.name << ": " << describe(c.problem));
    const OptimisationResult r = optimise(c.problem, solver_options("ipopt"));
    INFO(r.solver.status << ", from " << r.start);
    REQUIRE(r.solver.termination == Termination::kSuccess);
    CHECK(check_promises(r.trajectory, c.problem).empty());
    CHECK(r.trajectory.duration() <= r.seed_objective * (1.0 + 1e-9));
    if (r.start_duration) CHECK(r.trajectory.duration() <= *r.start_duration * (1.0 + 1e-9));
  }
}

TEST_CASE("min-time with waypoint times keeps them, and given via velocities", "[optimise]") {
  Problem p = random_problem(2, 2, 7);
  p.waypoints[1].qd = Eigen::Vector2d(0.5, -0.25);
  const OptimisationResult free = optimise(p, solver_options("ipopt"));
  REQUIRE(free.solver.termination == Termination::kSuccess);
  CHECK(check_promises(free.trajectory, p).empty());
  // Times 10 % longer than the free optimum's, per segment.
  const WaypointStates along = states_along(free.trajectory, p);
  double t = 0.0;
  p.waypoints[0].t = 0.0;
  for (std::size_t k = 1; k < p.waypoints.size(); ++k) p.waypoints[k].t = t += 1.1 * along.durations[k - 1];
  const OptimisationResult timed = optimise(p, solver_options("ipopt"));
  REQUIRE(timed.solver.termination == Termination::kSuccess);
  CHECK_THAT(timed.trajectory.duration(), WithinRel(*p.waypoints.back().t, 1e-12));
  for (const Waypoint& w : p.waypoints) {
    CHECK(test::check_state(timed.trajectory, *w.t, 0, w.q, 1e-9, "waypoint at its time").empty());
  }
  CHECK(test::check_state(timed.trajectory, *p.waypoints[1].t, 1, *p.waypoints[1].qd, 1e-9, "via velocity").empty());
  CHECK(check_promises(timed.trajectory, p).empty());
}

TEST_CASE("min-time with task-space rows: the tool speed at the via points and the segment duration bounds hold",
          "[optimise]") {
  Problem p = random_problem(3, 2, 31);
  const OptimisationResult free = optimise(p, solver_options("ipopt"));
  REQUIRE(free.solver.termination == Termination::kSuccess);
  const WaypointStates before = states_along(free.trajectory, p);
  Eigen::MatrixXd J(3, 3);
  J << 0.3, -0.2, 0.1, 0.0, 0.5, -0.4, 0.2, 0.1, 0.6;
  const double limit = 0.25 * (J * before.velocity.row(1).transpose()).norm();
  p.optimise.via_speed_limits = {{1, J, limit}};
  p.optimise.min_segment_durations = {0.0, 0.0, 1.5 * before.durations[2]};
  const OptimisationResult bounded = optimise(p, solver_options("ipopt"));
  REQUIRE(bounded.solver.termination == Termination::kSuccess);
  const WaypointStates after = states_along(bounded.trajectory, p);
  CHECK((J * after.velocity.row(1).transpose()).norm() <= limit * (1 + 1e-7));
  CHECK(after.durations[2] >= 1.5 * before.durations[2] * (1 - 1e-9));
  CHECK(bounded.trajectory.duration() >= free.trajectory.duration());
  CHECK(check_promises(bounded.trajectory, p).empty());
}

TEST_CASE("min-jerk rest to rest without active limits: the 10-15-6 quintic, integral of j^2 = 720 h^2 / T^5",
          "[optimise]") {
  for (const char* solver : {"ipopt", "nlopt"}) {
    const double h = 1.3, T = 2.0;
    Problem p = make_problem({Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, h)}, 100.0, 100.0, 100.0);
    p.optimise.objective = "min-jerk";
    p.optimise.duration = T;
    const OptimisationResult r = optimise(p, solver_options(solver));
    REQUIRE(r.solver.termination == Termination::kSuccess);
    CHECK_THAT(r.trajectory.duration(), WithinRel(T, 1e-12));
    CHECK_THAT(r.trajectory.integral_of_squared(3)[0], WithinRel(720.0 * h * h / std::pow(T, 5), 1e-6));
    CHECK_THAT(r.trajectory.value(T / 2)[0], WithinAbs(h / 2, 1e-9));
  }
}

TEST_CASE("min-jerk through via points: total time kept, limits held, C4 where no limit is active", "[optimise]") {
  Problem p = random_problem(3, 3, 21);
  p.limits.velocity.setConstant(100.0);
  p.limits.acceleration.setConstant(100.0);
  p.limits.jerk.setConstant(1000.0);
  p.optimise.objective = "min-jerk";
  p.optimise.duration = 6.0;
  const OptimisationResult ipopt = optimise(p, solver_options("ipopt"));
  const OptimisationResult nlopt = optimise(p, solver_options("nlopt"));
  REQUIRE(ipopt.solver.termination == Termination::kSuccess);
  REQUIRE(nlopt.solver.termination == Termination::kSuccess);
  CHECK_THAT(ipopt.trajectory.duration(), WithinRel(6.0, 1e-9));
  CHECK(check_promises(ipopt.trajectory, p).empty());
  CHECK(ipopt.solver.objective <= ipopt.seed_objective);
  CHECK_THAT(nlopt.solver.objective, WithinRel(ipopt.solver.objective, 1e-3));
  // Unconstrained optimality in the via states and times makes jerk and snap continuous (the quintic spline).
  CHECK(test::check_continuity(ipopt.trajectory, 4, 1e-4).empty());
}

TEST_CASE("time-jerk: a larger jerk weight gives a longer, smoother trajectory", "[optimise]") {
  Problem p = random_problem(2, 2, 5);
  p.optimise.objective = "time-jerk";
  double previous_duration = 0.0, previous_jerk = std::numeric_limits<double>::infinity();
  for (double w : {0.001, 0.01, 0.1, 1.0}) {
    p.optimise.weight_jerk = w;
    const OptimisationResult r = optimise(p, solver_options("ipopt"));
    INFO("w_j = " << w << ": " << r.solver.status);
    REQUIRE(r.solver.termination == Termination::kSuccess);
    CHECK(check_promises(r.trajectory, p).empty());
    const std::vector<double> jerk = r.trajectory.integral_of_squared(3);
    const double cost = jerk[0] / std::pow(p.limits.jerk[0], 2) + jerk[1] / std::pow(p.limits.jerk[1], 2);
    CHECK(r.trajectory.duration() >= previous_duration);
    CHECK(cost <= previous_jerk * (1 + 1e-9));
    previous_duration = r.trajectory.duration();
    previous_jerk = cost;
  }
}

TEST_CASE("time-jerk: a small jerk weight approaches the min-time optimum, which one quintic per segment cannot",
          "[optimise]") {
  // Issue 14. The quintic transcription alone stops at its own minimum time as w_j -> 0 (the default problem:
  // 1.7471 s at every w_j <= 0.01 against min-time's 1.6419 s); the piecewise-constant-jerk stage from the min-time
  // optimum (100 steps per segment) approaches it. Never below it: the grid's trajectories are feasible, and min-time
  // is below its own 100-step grid bound (min_time_bound_test.cc). Measured: within 0.004 % at w_j = 1e-4.
  for (const int seed : {5, 6}) {
    Problem p = random_problem(3, 2, seed);
    const double fastest = optimise(p, solver_options("ipopt")).trajectory.duration();
    p.optimise.objective = "time-jerk";
    p.optimise.weight_jerk = 1e-4;
    const OptimisationResult r = optimise(p, solver_options("ipopt"));
    INFO("seed " << seed << ": min-time " << fastest << " s, time-jerk " << r.trajectory.duration() << " s ("
                 << r.solver.status << ")");
    REQUIRE(r.solver.termination == Termination::kSuccess);
    CHECK(check_promises(r.trajectory, p).empty());
    CHECK(r.trajectory.duration() >= fastest * (1.0 - 1e-6));
    CHECK(r.trajectory.duration() <= fastest * (1.0 + 1e-3));
  }
}

TEST_CASE("time-jerk: where the quintic NLP does not converge, the piecewise-constant-jerk stage gives the result",
          "[optimise]") {
  // From a random search of time-jerk problems: jerk limits of 0.05 against accelerations of 0.25 (ramps of 5 s,
  // segments of hundreds of seconds). The quintic NLP ends with Search_Direction_Becomes_Too_Small at every weight
  // from 0.01 to 100 (29 of 200 such random problems did; none once the stage took over).
  Problem p = test::problem_through({Eigen::Vector2d(19.550414639401321, 14.38241544064827),
                                     Eigen::Vector2d(13.939393375580742, 13.581882237553664),
                                     Eigen::Vector2d(-32.276481052426767, -9.378981630424482),
                                     Eigen::Vector2d(26.690822893179774, 23.992035618256637)},
                                    1.0, 1.0, 1.0);
  p.limits.velocity = Eigen::Vector2d(0.11465775870148108, 0.12836001535031372);
  p.limits.acceleration = Eigen::Vector2d(0.25389049772203909, 0.24669318258909081);
  p.limits.jerk = Eigen::Vector2d(0.051633182867946131, 0.049057149703399097);
  const double fastest = optimise(p, solver_options("ipopt")).trajectory.duration();
  p.optimise.objective = "time-jerk";
  p.optimise.weight_jerk = 1.0;
  const OptimisationResult r = optimise(p, solver_options("ipopt"));
  INFO(r.solver.status);
  REQUIRE(r.solver.termination == Termination::kSuccess);
  CHECK_THAT(r.solver.status, Catch::Matchers::Contains("in the quintic NLP") && Catch::Matchers::Contains("taken"));
  CHECK(check_promises(r.trajectory, p).empty());
  CHECK(r.trajectory.duration() >= fastest * (1.0 - 1e-6));
}

TEST_CASE("optimise: inconsistent problems are refused with the field, waypoint, joint and value named",
          "[optimise]") {
  const auto message = [](Problem p) {
    try {
      (void)optimise(p, solver_options("ipopt"));
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  using Catch::Matchers::Contains;
  Problem p = random_problem(2, 1, 1);
  Problem zero = p;
  zero.limits.jerk[1] = 0.0;
  CHECK_THAT(message(zero), Contains("jerk") && Contains("joint 2"));
  Problem fast = p;
  fast.waypoints[1].qd = Eigen::Vector2d(0.0, 10.0);
  CHECK_THAT(message(fast), Contains("waypoints[1].qd[1]") && Contains("velocity limit"));
  Problem unlimited = p;
  unlimited.limits.velocity[0] = std::numeric_limits<double>::infinity();
  CHECK_THAT(message(unlimited), Contains("limits.velocity[0]"));
  Problem accelerating = p;
  accelerating.waypoints[1].qdd = Eigen::Vector2d(1.0, 0.0);
  CHECK_THAT(message(accelerating), Contains("waypoints[1].qdd[0]") && Contains("zero acceleration"));
  Problem no_duration = p;
  no_duration.optimise.objective = "min-jerk";
  CHECK_THAT(message(no_duration), Contains("optimise.duration"));
  Problem lengths = p;
  lengths.waypoints[2].q = Eigen::VectorXd::Zero(3);
  CHECK_THAT(message(lengths), Contains("waypoints[2].q"));
  // A repeated waypoint at rest: the seed took no time between them, and the search found no break to pass it at
  // ("the seed does not pass waypoints[1] at a break", an internal error). Moving off it, or with times, is valid.
  Problem repeated = random_problem(2, 2, 1);
  repeated.waypoints[1].q = repeated.waypoints[0].q;
  CHECK_THAT(message(repeated), Contains("waypoints[1] repeats waypoints[0]"));
  repeated.waypoints[1].q = Eigen::Vector2d(0.25, 0.5);
  repeated.waypoints[2].q = repeated.waypoints[1].q;
  CHECK_THAT(message(repeated), Contains("waypoints[2] repeats waypoints[1]"));
  repeated.waypoints[0].qd = Eigen::Vector2d(0.5, 0.0);
  repeated.waypoints[1].q = repeated.waypoints[0].q;
  repeated.waypoints[2].q = Eigen::Vector2d(1.0, -1.0);
  CHECK(optimise(repeated, solver_options("ipopt")).solver.termination == Termination::kSuccess);
  CHECK_THROWS_AS(solver_options("snopt"), InvalidInput);
  CHECK_THROWS_AS(solver_options("nlopt:lbfgs"), InvalidInput);
}

TEST_CASE("min-time through via points: a long excursion the NLP's trajectory meets only within its tolerance",
          "[optimise]") {
  // One joint at 2.39 rad/s away from its via points under A = 0.026: 91 s of braking, 110 rad out and back. The
  // NLP's trajectory misses the goal by 4.8e-9 rad (its constraint tolerance, scaled), more than the 1e-9 at which
  // the search read the states at its breaks: an internal error, where the NLP's own states serve.
  Problem p = make_problem({Eigen::VectorXd::Constant(1, -0.033245156468598637),
                            Eigen::VectorXd::Constant(1, -0.090239636577342741),
                            Eigen::VectorXd::Constant(1, -0.083353296107331373),
                            Eigen::VectorXd::Constant(1, -0.012811521461673031)},
                           5.16050251547, 0.0263357464695, 848.644043562);
  p.waypoints[0].qd = Eigen::VectorXd::Constant(1, 2.3942690179629684);
  p.waypoints[3].qd = Eigen::VectorXd::Constant(1, -0.41179541054531399);
  for (const char* solver : {"ipopt", "nlopt"}) {  // the grid start; NLopt's NLP start first
    const OptimisationResult r = optimise(p, solver_options(solver));
    INFO(solver << ": " << r.solver.status << ", from " << r.start);
    REQUIRE(r.solver.termination == Termination::kSuccess);
    CHECK(check_promises(r.trajectory, p).empty());
    CHECK(r.trajectory.duration() <= *r.start_duration * (1.0 + 1e-9));
  }
}

TEST_CASE("optimise: an infeasible min-jerk duration ends with the solver's own status, not an exception",
          "[optimise]") {
  Problem p = random_problem(2, 1, 9);
  p.optimise.objective = "min-jerk";
  p.optimise.duration = 0.05;  // far below what the limits allow
  const OptimisationResult r = optimise(p, solver_options("ipopt"));
  CHECK(r.solver.termination != Termination::kSuccess);
  CHECK_FALSE(r.solver.status.empty());
  CHECK(r.solver.status != "Solve_Succeeded");
}

}  // namespace
}  // namespace trajan::optimise
