// Time-optimal path parameterisation by reachability analysis (issue 21).

#include "trajan/path/time_optimal_parameterisation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "support/robots.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/path/cartesian_path.h"
#include "trajan/robot/kinematics.h"

using Catch::Matchers::Contains;
using namespace trajan;
using namespace trajan::test;

namespace {

// A straight joint-space path q(s) = from + s (to - from) / |to - from|, s in [0, |to - from|].
PiecewisePolynomial straight_path(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
  const double length = (to - from).norm();
  std::vector<double> c;
  for (int i = 0; i < from.size(); ++i) c.insert(c.end(), {from[i], (to[i] - from[i]) / length});
  return PiecewisePolynomial({0.0, length}, static_cast<int>(from.size()), 1, c);
}

// A curved two-joint path: q(s) = from + s d + s^2 (1 - s) w, s in [0, 1].
PiecewisePolynomial curved_path() {
  const Eigen::Vector2d from(-0.5, 1.5), d(1.3, -1.2), w(0.8, 0.6);
  std::vector<double> c;
  for (int i = 0; i < 2; ++i) c.insert(c.end(), {from[i], d[i], w[i], -w[i]});
  return PiecewisePolynomial({0.0, 1.0}, 2, 3, c);
}

JointLimits kinematic(int n, double v, double a) {
  JointLimits l = JointLimits::unlimited(n);
  l.velocity.setConstant(v);
  l.acceleration.setConstant(a);
  return l;
}

// |tau| / tau_max at every grid point, with u of the interval that starts there (the last point: the one before).
double largest_torque_ratio(const Robot& r, const PiecewisePolynomial& path, const TimeOptimalPath& t,
                            bool* within) {
  double worst = 0.0;
  *within = true;
  for (std::size_t i = 0; i < t.s.size(); ++i) {
    const int segment = path.segment_index(t.s[i]);
    const Eigen::VectorXd q = path.derivative_on_segment(segment, t.s[i], 0);
    const Eigen::VectorXd dq = path.derivative_on_segment(segment, t.s[i], 1);
    const Eigen::VectorXd ddq = path.derivative_on_segment(segment, t.s[i], 2);
    const std::size_t k = std::min(i, t.s.size() - 2);  // the interval that starts at i (the last: the one before)
    const double u = (t.x[k + 1] - t.x[k]) / (2.0 * (t.s[k + 1] - t.s[k])), x = t.x[i];
    const Eigen::VectorXd tau = inverse_dynamics(r, q, dq * std::sqrt(x), dq * u + ddq * x);
    for (int j = 0; j < r.num_joints(); ++j) {
      const double ratio = std::abs(tau[j]) / r.links[j].torque_limit;
      worst = std::max(worst, ratio);
      if (ratio > 1.0 + 1e-9) *within = false;
    }
  }
  return worst;
}

double worst_violation(const PiecewisePolynomial& t, const JointLimits& l) {
  double worst = 0.0;
  const std::vector<PeakValue> v = t.peak_abs(1), a = t.peak_abs(2);
  for (int i = 0; i < t.num_joints(); ++i) {
    worst = std::max({worst, v[i].value / l.velocity[i] - 1.0, a[i].value / l.acceleration[i] - 1.0});
  }
  return worst;
}

}  // namespace

TEST_CASE("one joint on a straight path, velocity and acceleration only: the trapezoid's minimum time",
          "[path][topp]") {
  const PiecewisePolynomial path = straight_path(Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 1.0));
  SECTION("the switch points on the grid: exact") {
    const TimeOptimalPath t = time_optimal_parameterisation(path, kinematic(1, 1.0, 2.0));
    CHECK(t.duration() == Approx(1.0 / 1.0 + 1.0 / 2.0).epsilon(1e-12));  // h / V + V / A
    CHECK(t.trajectory.value(t.duration())[0] == Approx(1.0).epsilon(1e-12));
    CHECK(worst_violation(t.trajectory, kinematic(1, 1.0, 2.0)) < 1e-12);
  }
  SECTION("between grid points: within the grid's resolution, converging") {
    const double exact = 1.0 / 1.0 + 1.0 / 1.7;
    double previous_error = INFINITY;
    for (int intervals : {100, 1000, 10000}) {
      ParameterisationOptions o;
      o.grid_intervals = intervals;
      const TimeOptimalPath t = time_optimal_parameterisation(path, kinematic(1, 1.0, 1.7), o);
      const double error = std::abs(t.duration() - exact) / exact;
      INFO(intervals << " intervals: " << t.duration() << " s against " << exact);
      CHECK(error < 1.0 / (static_cast<double>(intervals) * intervals));
      CHECK(error <= previous_error);
      previous_error = error;
    }
  }
}

TEST_CASE("the two-link arm under torque limits (friction included): the binding torque equals its limit, slower than "
          "the kinematic optimum",
          "[path][topp]") {
  const Robot r = twolink_with_drives();
  const PiecewisePolynomial path = curved_path();
  const JointLimits limits = kinematic(2, 3.0, 20.0);
  const TimeOptimalPath free = time_optimal_parameterisation(path, limits);
  ParameterisationOptions o;
  o.robot = &r;
  const TimeOptimalPath bound = time_optimal_parameterisation(path, limits, o);
  INFO("kinematic " << free.duration() << " s, with torque " << bound.duration() << " s, " << bound.friction_passes
                    << " friction passes");
  CHECK(bound.duration() > 1.05 * free.duration());
  CHECK(bound.friction_passes > 1);
  bool within = false;
  CHECK(largest_torque_ratio(r, path, bound, &within) == Approx(1.0).epsilon(1e-6));
  CHECK(within);
  // The trajectory passes the path's grid points at the grid times, from rest to rest.
  CHECK(bound.trajectory.derivative(0.0, 1).norm() == 0.0);
  CHECK(bound.trajectory.derivative(bound.duration(), 1).norm() < 1e-12);
  const std::vector<double>& breaks = bound.trajectory.breaks();
  for (std::size_t i = 0; i < breaks.size(); i += 97) {
    CHECK((bound.trajectory.value(breaks[i]) - path.value(bound.s[i])).norm() < 1e-12);
  }
}

TEST_CASE("limits on the written trajectory: violations between grid points shrink with the grid", "[path][topp]") {
  const PiecewisePolynomial path = curved_path();
  const JointLimits limits = kinematic(2, 1.0, 4.0);
  double previous = INFINITY, previous_duration = 0.0;
  for (int intervals : {50, 500, 5000}) {
    ParameterisationOptions o;
    o.grid_intervals = intervals;
    const TimeOptimalPath t = time_optimal_parameterisation(path, limits, o);
    const double violation = worst_violation(t.trajectory, limits);
    INFO(intervals << " intervals: " << t.duration() << " s, worst violation " << violation);
    CHECK(violation < 2.0 / (static_cast<double>(intervals) * intervals));  // second order in the step
    CHECK(violation < previous);
    if (previous_duration > 0.0) CHECK(std::abs(t.duration() - previous_duration) < 2e-2 * previous_duration);
    previous = violation;
    previous_duration = t.duration();
  }
}

TEST_CASE("a path the drives cannot hold is an error naming where", "[path][topp]") {
  Robot r = load_shipped_robot("twolink.yaml");
  r.links[0].torque_limit = 5.0;  // gravity alone needs more on part of the path
  r.links[1].torque_limit = 50.0;
  ParameterisationOptions o;
  o.robot = &r;
  CHECK_THROWS_WITH(time_optimal_parameterisation(curved_path(), kinematic(2, 3.0, 20.0), o),
                    Contains("the path cannot be followed at s = ") && Contains("grid point"));
  o.start_speed = -1.0;
  CHECK_THROWS_WITH(time_optimal_parameterisation(curved_path(), kinematic(2, 3.0, 20.0), o),
                    Contains("must be >= 0"));
  o.start_speed = 10.0;  // far faster than can be stopped
  r.links[0].torque_limit = 100.0;
  CHECK_THROWS_WITH(time_optimal_parameterisation(curved_path(), kinematic(2, 3.0, 20.0), o),
                    Contains("the start speed sdot = 10 is not controllable"));
}

TEST_CASE("a task-space path through IK: the PUMA 560's tool stays on a line and on an arc, and TOPP keeps a tool "
          "speed limit",
          "[path][topp]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  Eigen::VectorXd seed(6);
  seed << 0, 0.7, -2.6, 0, 0.4, 0;
  const Eigen::Isometry3d start = forward_kinematics(r, seed);
  const Eigen::Vector3d p0 = start.translation();
  // A straight line (collinear points: the curve is the line) and a quarter arc of radius 5 cm (points on it every
  // 2 degrees, its tangent and curvature at the ends).
  const std::vector<Eigen::Vector3d> line{p0, p0 + Eigen::Vector3d(0.05, 0.0, 0.0), p0 + Eigen::Vector3d(0.1, 0, 0)};
  std::vector<Eigen::Vector3d> arc;
  const double radius = 0.05;
  const Eigen::Vector3d centre = p0 + Eigen::Vector3d(0.0, radius, 0.0);
  for (int k = 0; k <= 45; ++k) {
    const double a = -M_PI / 2 + M_PI / 2 * k / 45.0;
    arc.push_back(centre + radius * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  }
  // The path's parameter is the chord length: along it the arc runs at arc / chord = theta / (2 sin(theta / 2)).
  const double theta = M_PI / 2 / 45.0, speed = theta / (2 * std::sin(theta / 2));
  const PathEnds ends{speed * Eigen::Vector3d::UnitX(), speed * speed * Eigen::Vector3d(0, 1 / radius, 0),
                      speed * Eigen::Vector3d::UnitY(), speed * speed * Eigen::Vector3d(-1 / radius, 0, 0)};
  struct Case {
    const std::vector<Eigen::Vector3d>* points;
    const PathEnds* ends;
    std::function<double(const Eigen::Vector3d&)> distance;
  };
  const Case cases[] = {
      {&line, nullptr, [&](const Eigen::Vector3d& x) { return (x - p0).cross(Eigen::Vector3d::UnitX()).norm(); }},
      {&arc, &ends,
       [&](const Eigen::Vector3d& x) { return std::hypot((x - centre).head<2>().norm() - radius, x.z() - p0.z()); }},
  };
  for (const Case& c : cases) {
    const CartesianPath path = cartesian_path(r, *c.points, start.linear(), 0.0, seed, 1e-3, c.ends);
    double worst = 0.0, turned = 0.0;
    for (int k = 0; k <= 2000; ++k) {
      const double s = path.joints.duration() * k / 2000.0;
      const Eigen::Isometry3d tool = forward_kinematics(r, path.joints.value(s));
      worst = std::max(worst, c.distance(tool.translation()));

      turned = std::max(turned, Eigen::AngleAxisd(tool.linear() * start.linear().transpose()).angle());
    }
    INFO(c.points->size() << " points: the tool within " << worst << " m of the curve, turned by " << turned);
    CHECK(worst < 1e-9);
    CHECK(turned < 1e-9);
    // A tool speed limit of 20 mm/s: sdot <= 0.02 / |x'(s)|.
    ParameterisationOptions o;
    o.speed_limit = [&](double s) { return 0.02 / path.tool.derivative(s, 1).norm(); };
    const TimeOptimalPath t = time_optimal_parameterisation(path.joints, kinematic(6, 2.0, 10.0), o);
    const TrajectorySamples samples = t.trajectory.sample(1000.0);
    double fastest = 0.0;
    for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
      const Eigen::VectorXd q = samples.derivative[0].row(k).transpose(), qd = samples.derivative[1].row(k).transpose();
      fastest = std::max(fastest, (geometric_jacobian(r, q).topRows<3>() * qd).norm());
    }
    CHECK(fastest <= 0.02 * (1 + 1e-6));
    CHECK(fastest >= 0.02 * (1 - 1e-6));  // and reaches it: the feed binds on these short moves
  }
}
