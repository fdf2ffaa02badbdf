// The jerk-limited stage of path-min-time (issue 21, item 3).

#include "trajan/path/jerk_limited_parameterisation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "support/robots.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/path/jerk_limited_transcription.h"
#include "trajan/path/joint_path.h"
#include "trajan/path/path_grid.h"
#include "trajan/profiles/jerk_limited_motion.h"

using namespace trajan;
using namespace trajan::test;

namespace {

JointLimits limits_of(int n, double v, double a, double j) {
  JointLimits l = JointLimits::unlimited(n);
  l.velocity.setConstant(v);
  l.acceleration.setConstant(a);
  l.jerk.setConstant(j);
  return l;
}

// The largest |d^order q / dt^order| / limit over every joint, at the exact extrema of the polynomials.
double use_of(const PiecewisePolynomial& q, const JointLimits& l) {
  double worst = 0.0;
  const std::vector<PeakValue> v = q.peak_abs(1), a = q.peak_abs(2), j = q.peak_abs(3);
  for (int i = 0; i < q.num_joints(); ++i) {
    worst = std::max({worst, v[i].value / l.velocity[i], a[i].value / l.acceleration[i], j[i].value / l.jerk[i]});
  }
  return worst;
}

}  // namespace

TEST_CASE("jerk-limited path: one joint on a straight path, never faster than the exact double-S optimum and close "
          "to it, every limit held at the exact extrema",
          "[path][jerk]") {
  // q(s) = s on [0, 1]: the problem is the rest-to-rest jerk-limited motion, whose time optimum the state-to-state
  // solver gives exactly (profiles/jerk_limited_motion, its own tests against a brute force).
  const PiecewisePolynomial path({0.0, 1.0}, 1, 1, {0.0, 1.0});
  const JointLimits limits = limits_of(1, 1.0, 2.0, 10.0);
  const double optimum = time_optimal_motion({0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 2.0, 10.0}).duration();
  double previous = INFINITY;
  for (const int intervals : {50, 100, 400}) {
    ParameterisationOptions o;
    o.jerk_grid_intervals = intervals;
    const TimeOptimalPath t = parameterise_path(path, limits, o);
    INFO(intervals << " intervals: " << t.duration() << " s against the optimum " << optimum << " s (TOPP-RA without "
                   << "jerk " << t.jerk_stage.seed_duration << " s), slowed by " << t.time_scale << ", "
                   << t.jerk_stage.solver.status);
    REQUIRE(t.jerk_stage.ran);
    REQUIRE(t.jerk_stage.solver.termination == Termination::kSuccess);
    CHECK(t.duration() >= optimum * (1.0 - 1e-9));
    CHECK(t.duration() <= optimum * (1.0 + 0.05 / intervals));  // measured: 0.054 % at 50, 0.001 % at 400
    CHECK(t.duration() <= previous * (1.0 + 1e-9));
    previous = t.duration();
    CHECK(use_of(t.trajectory, limits) <= 1.0 + 1e-9);
    // From rest to rest at the path's ends, continuous to the acceleration.
    CHECK(std::abs(t.trajectory.value(t.duration())[0] - 1.0) < 1e-9);
    for (const double at : {0.0, t.duration()}) {
      CHECK(std::abs(t.trajectory.derivative(at, 1)[0]) < 1e-9);
      CHECK(std::abs(t.trajectory.derivative(at, 2)[0]) < 1e-9);
    }
    for (const int order : {0, 1, 2}) CHECK(t.trajectory.max_jump(order)[0] < 1e-7);
  }
}

TEST_CASE("jerk-limited path: the Panda along a joint spline under velocity, acceleration, jerk and torque limits",
          "[path][jerk]") {
  // Franka's published joint limits; the URDF's effort limits.
  const Robot robot = load_shipped_robot("panda.urdf");
  JointLimits limits = JointLimits::unlimited(7);
  limits.velocity << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61;
  limits.acceleration << 15, 7.5, 10, 12.5, 15, 20, 20;
  limits.jerk << 7500, 3750, 5000, 6250, 7500, 10000, 10000;
  Eigen::VectorXd a(7), b(7), c(7);
  a << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  b << 1.2, -0.3, 0.4, -1.8, 0.3, 1.9, 0.2;
  c << 2.0, 0.4, -0.2, -1.2, -0.4, 2.4, 1.2;
  const PiecewisePolynomial path = joint_path({a, b, c});
  ParameterisationOptions o;
  o.robot = &robot;
  const TimeOptimalPath t = parameterise_path(path, limits, o);
  INFO(t.duration() << " s, TOPP-RA without jerk " << t.jerk_stage.seed_duration << " s, slowed by "
                    << t.time_scale);
  REQUIRE(t.jerk_stage.solver.termination == Termination::kSuccess);
  CHECK(t.duration() > t.jerk_stage.seed_duration);
  CHECK(t.duration() < 1.1 * t.jerk_stage.seed_duration);
  CHECK(use_of(t.trajectory, limits) <= 1.0 + 1e-9);
  // The torque at the stage's checks (kTorqueChecksPerInterval per interval) and, between them, at 10 kHz.
  const TrajectorySamples samples = t.trajectory.sample(10000.0);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
    const Eigen::VectorXd tau = inverse_dynamics(robot, samples.derivative[0].row(k).transpose(),
                                                 samples.derivative[1].row(k).transpose(),
                                                 samples.derivative[2].row(k).transpose());
    for (int i = 0; i < 7; ++i) worst = std::max(worst, std::abs(tau[i]) / robot.links[i].torque_limit);
  }
  CHECK(worst <= 1.0 + 1e-6);
  // The path is followed: at every break, the trajectory is on the path at the stage's s.
  for (std::size_t i = 0; i < t.s.size(); i += 7) {
    CHECK((t.trajectory.value(t.trajectory.breaks()[i]) - path.value(t.s[i])).norm() < 1e-9);
  }
}

TEST_CASE("jerk-limited transcription: exact Jacobian and Hessian of the Lagrangian against central differences",
          "[path][jerk]") {
  Robot robot = twolink_with_drives();
  robot.coulomb_smoothing = 0.05;  // smooth, so that the friction's derivatives exist
  const Eigen::Vector2d p0(-0.5, 1.5), p1(0.4, 0.2), p2(1.0, 0.9);
  const PiecewisePolynomial path = joint_path({p0, p1, p2});
  const JointLimits limits = limits_of(2, 3.0, 20.0, 200.0);
  ParameterisationOptions o;
  o.robot = &robot;
  const std::vector<GridPoint> grid = path_grid_at(path, limits, o, {0.0, 0.3, path.breaks()[1], 1.4, path.end_time()});
  JerkLimitedTranscription::Seed seed{{0.0, 0.4, 0.9, 0.5, 0.0}, {0.3, 0.2, 0.25, 0.4}};
  const JerkLimitedTranscription nlp(grid, limits, &robot, seed);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.5, 1.5), sign(-1.0, 1.0);
  Eigen::VectorXd z = nlp.initial_point();
  for (Eigen::Index k = 0; k < z.size(); ++k) z[k] = (z[k] == 0.0 ? 0.3 * sign(rng) : z[k] * u(rng));
  Eigen::VectorXd lambda(nlp.num_constraints());
  for (Eigen::Index r = 0; r < lambda.size(); ++r) lambda[r] = sign(rng);
  const std::vector<std::pair<int, int>> jacobian = nlp.jacobian_structure();
  const Eigen::VectorXd values = nlp.jacobian_values(z);
  Eigen::MatrixXd exact = Eigen::MatrixXd::Zero(nlp.num_constraints(), z.size());
  for (std::size_t e = 0; e < jacobian.size(); ++e) exact(jacobian[e].first, jacobian[e].second) += values[e];
  const std::vector<std::pair<int, int>> hessian = nlp.hessian_structure();
  const Eigen::VectorXd second = nlp.hessian_values(z, 1.0, lambda);
  Eigen::MatrixXd exact_hessian = Eigen::MatrixXd::Zero(z.size(), z.size());
  for (std::size_t e = 0; e < hessian.size(); ++e) exact_hessian(hessian[e].first, hessian[e].second) += second[e];
  const double step = 1e-6;
  for (Eigen::Index k = 0; k < z.size(); ++k) {
    Eigen::VectorXd up = z, down = z;
    up[k] += step, down[k] -= step;
    const Eigen::VectorXd column = (nlp.constraints(up) - nlp.constraints(down)) / (2.0 * step);
    INFO("variable " << k);
    CHECK((column - exact.col(k)).lpNorm<Eigen::Infinity>() < 1e-6 * std::max(1.0, column.lpNorm<Eigen::Infinity>()));
    // d/dz_k of lambda^T J(z): the Hessian's column k (lower triangle stored: mirror it).
    Eigen::MatrixXd ju = Eigen::MatrixXd::Zero(nlp.num_constraints(), z.size()), jd = ju;
    const Eigen::VectorXd vu = nlp.jacobian_values(up), vd = nlp.jacobian_values(down);
    for (std::size_t e = 0; e < jacobian.size(); ++e) {
      ju(jacobian[e].first, jacobian[e].second) += vu[e];
      jd(jacobian[e].first, jacobian[e].second) += vd[e];
    }
    const Eigen::VectorXd numeric = ((ju - jd).transpose() * lambda) / (2.0 * step);
    const Eigen::MatrixXd full = exact_hessian + exact_hessian.transpose() -
                                 Eigen::MatrixXd(exact_hessian.diagonal().asDiagonal());
    CHECK((numeric - full.col(k)).lpNorm<Eigen::Infinity>() < 1e-5 * std::max(1.0, numeric.lpNorm<Eigen::Infinity>()));
  }
}

TEST_CASE("jerk-limited path: bad options are named", "[path][jerk]") {
  const PiecewisePolynomial path({0.0, 1.0}, 1, 1, {0.0, 1.0});
  const JointLimits limits = limits_of(1, 1.0, 2.0, 10.0);
  ParameterisationOptions o;
  o.jerk_grid_intervals = 1;
  CHECK_THROWS_WITH(parameterise_path(path, limits, o), Catch::Matchers::Contains("jerk_grid_intervals = 1"));
  o.jerk_grid_intervals = 100;
  o.end_speed = 0.5;
  CHECK_THROWS_WITH(parameterise_path(path, limits, o), Catch::Matchers::Contains("starts and ends at rest"));
}
