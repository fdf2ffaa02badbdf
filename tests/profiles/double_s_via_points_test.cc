#include "trajan/profiles/double_s_via_points.h"

#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"
#include "trajan/profiles/double_s.h"
#include "trajan/profiles/synchronise.h"

namespace trajan {
namespace {

using Catch::Matchers::Contains;

struct ViaProblem {
  Eigen::MatrixXd q;
  JointLimits limits;
  Eigen::VectorXd vs, vg;
  std::string describe() const {
    std::ostringstream m;
    m << "q =\n" << q << "\nvmax " << limits.velocity.transpose() << "\namax " << limits.acceleration.transpose()
      << "\njmax " << limits.jerk.transpose() << "\nv_start " << vs.transpose() << "\nv_goal " << vg.transpose();
    return m.str();
  }
};

ViaProblem random_problem(std::mt19937& rng, bool moving_ends) {
  std::uniform_real_distribution<double> u(-2.0, 2.0), limit(0.5, 3.0), unit(0.0, 1.0);
  const int joints = 1 + static_cast<int>(rng() % 6), points = 3 + static_cast<int>(rng() % 5);
  ViaProblem p;
  p.q.resize(points, joints);
  for (int k = 0; k < points; ++k)
    for (int i = 0; i < joints; ++i) p.q(k, i) = u(rng);
  p.limits.velocity.resize(joints);
  p.limits.acceleration.resize(joints);
  p.limits.jerk.resize(joints);
  p.vs = p.vg = Eigen::VectorXd::Zero(joints);
  for (int i = 0; i < joints; ++i) {
    p.limits.velocity[i] = limit(rng);
    p.limits.acceleration[i] = 2.0 * limit(rng);
    p.limits.jerk[i] = 10.0 * limit(rng);
    if (moving_ends) {
      p.vs[i] = (2.0 * unit(rng) - 1.0) * p.limits.velocity[i];
      p.vg[i] = (2.0 * unit(rng) - 1.0) * p.limits.velocity[i];
    }
  }
  return p;
}

// Everything the header promises of one plan, as the first failure (empty on success).
std::string check_plan(const ViaProblem& in, const DoubleSViaPointPlan& plan, const PiecewisePolynomial& t) {
  const int n = static_cast<int>(in.q.rows()) - 1;
  if (std::string f = test::check_continuity(t, 2, 1e-9); !f.empty()) return f;
  if (std::string f = test::check_limits(t, in.limits, 3, 1e-9); !f.empty()) return f;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(in.q.cols());
  for (auto f : {test::check_state(t, 0.0, 0, in.q.row(0).transpose(), 1e-12, "start"),
                 test::check_state(t, 0.0, 1, in.vs, 1e-12, "start velocity"),
                 test::check_state(t, 0.0, 2, zero, 1e-12, "start acceleration"),
                 test::check_state(t, t.end_time(), 0, in.q.row(n).transpose(), 1e-9, "goal"),
                 test::check_state(t, t.end_time(), 1, in.vg, 1e-9, "goal velocity"),
                 test::check_state(t, t.end_time(), 2, zero, 1e-9, "goal acceleration")}) {
    if (!f.empty()) return f;
  }
  if (std::abs(t.end_time() - plan.duration()) > 1e-9 * plan.duration()) return "duration differs from the plan's";
  for (int k = 0; k <= n; ++k) {
    const double c = plan.corner_times[k], D = plan.blend_durations[k];
    const Eigen::VectorXd corner = plan.corners.row(k).transpose();
    const Eigen::VectorXd v_in = k == 0 ? in.vs : Eigen::VectorXd(plan.line_velocities.row(k - 1).transpose());
    const Eigen::VectorXd v_out = k == n ? in.vg : Eigen::VectorXd(plan.line_velocities.row(k).transpose());
    // Blends do not overlap: each starts after the previous one ends.
    if (k > 0 && c - D / 2.0 < plan.corner_times[k - 1] + plan.blend_durations[k - 1] / 2.0 - 1e-12) {
      return "blend " + std::to_string(k) + " overlaps the previous one";
    }
    // The blend starts on the incoming line and ends on the outgoing one, both through the corner at c.
    for (auto f : {test::check_state(t, c - D / 2.0, 0, corner - v_in * D / 2.0, 1e-9, "blend start on its line"),
                   test::check_state(t, c + D / 2.0, 0, corner + v_out * D / 2.0, 1e-9, "blend end on its line"),
                   test::check_state(t, c + D / 2.0, 1, v_out, 1e-9, "blend end velocity")}) {
      if (!f.empty()) return "corner " + std::to_string(k) + ": " + f;
    }
    if (k == 0 || k == n) continue;
    if ((corner - in.q.row(k).transpose()).norm() != 0.0) return "a via corner is not its via point";
    // How close the trajectory passes: |e| in [|dv| D / 12, |dv| D / 8] (header).
    const Eigen::VectorXd e = t.value(c) - corner;
    for (int i = 0; i < e.size(); ++i) {
      const double dv = std::abs(v_out[i] - v_in[i]);
      if (std::abs(e[i]) < dv * D / 12.0 * (1 - 1e-9) - 1e-12 || std::abs(e[i]) > dv * D / 8.0 * (1 + 1e-9) + 1e-12) {
        std::ostringstream m;
        m << "via point " << k << " joint " << i + 1 << ": deviation " << e[i] << " outside [" << dv * D / 12.0
          << ", " << dv * D / 8.0 << "]";
        return m.str();
      }
    }
  }
  return {};
}

TEST_CASE("double-s through via points: C2, within every limit at exact extrema, blends on their lines, deviation "
          "within |dv| D / 12 .. |dv| D / 8 (1,000 random problems)",
          "[profiles][double-s-via]") {
  std::mt19937 rng(3231323);
  int faster_than_stopping = 0, at_rest = 0;
  double worst_ratio = 0.0, ratio_sum = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const bool moving_ends = n % 2 == 1;
    const ViaProblem in = random_problem(rng, moving_ends);
    INFO(in.describe());
    const DoubleSViaPointPlan plan = plan_double_s_via_points(in.q, in.limits, in.vs, in.vg);
    const PiecewisePolynomial t = double_s_via_points(plan, in.limits);
    REQUIRE(check_plan(in, plan, t) == "");
    if (moving_ends) continue;
    ++at_rest;
    const PiecewisePolynomial stopping = stop_at_every_waypoint(
        in.q,
        [&](int i, double a, double b) {
          return double_s(plan_double_s({.q0 = a, .q1 = b, .vmax = in.limits.velocity[i],
                                         .amax = in.limits.acceleration[i], .jmax = in.limits.jerk[i]}));
        },
        std::nullopt);
    if (t.duration() < stopping.duration()) ++faster_than_stopping;
    worst_ratio = std::max(worst_ratio, t.duration() / stopping.duration());
    ratio_sum += t.duration() / stopping.duration();
  }
  // Not stopping saves time: measured 500 of 500, on average 20 % (worst case 1.3 %, where every segment is too short
  // to reach vmax and the blends fill the lines).
  INFO(faster_than_stopping << " of " << at_rest << " rest-to-rest problems faster than stopping at every via point; "
       << "duration / stopping: mean " << ratio_sum / at_rest << ", worst " << worst_ratio);
  CHECK(faster_than_stopping == at_rest);
  CHECK(ratio_sum / at_rest < 0.85);
}

TEST_CASE("double-s through via points: a straight-through via point needs no blend, a reversal stops at the turn",
          "[profiles][double-s-via]") {
  JointLimits limits{Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 2.0),
                     Eigen::VectorXd::Constant(1, 10.0)};
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(1);
  // 0 -> 1 -> 2 at one speed: the via corner has no velocity change, so the move is the two-point one on a line.
  Eigen::MatrixXd q(3, 1);
  q << 0.0, 1.0, 2.0;
  DoubleSViaPointPlan plan = plan_double_s_via_points(q, limits, rest, rest);
  CHECK(plan.blend_durations[1] == 0.0);
  CHECK_THAT(plan.line_velocities(0, 0), Catch::Matchers::WithinRel(1.0, 1e-12));
  const PiecewisePolynomial through = double_s_via_points(plan, limits);
  CHECK(std::abs(through.value(plan.corner_times[1])[0] - 1.0) < 1e-12);
  // 0 -> 1 -> 0: the velocity reverses in the via blend, which passes the turn short of the via point by
  // dv D / 8 .. dv D / 12.
  q << 0.0, 1.0, 0.0;
  plan = plan_double_s_via_points(q, limits, rest, rest);
  const PiecewisePolynomial turn = double_s_via_points(plan, limits);
  CHECK(std::abs(turn.derivative(plan.corner_times[1], 1)[0]) < 1e-12);
  CHECK(turn.value(plan.corner_times[1])[0] < 1.0);
  CHECK(test::check_limits(turn, limits, 3, 1e-12) == "");
}

TEST_CASE("double-s through via points refuses infinite limits and boundary velocities above the limit",
          "[profiles][double-s-via]") {
  JointLimits limits{Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(2.0, 2.0), Eigen::Vector2d(10.0, 10.0)};
  Eigen::MatrixXd q(3, 2);
  q << 0, 0, 1, 1, 2, 0;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(2);
  limits.jerk[1] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(plan_double_s_via_points(q, limits, rest, rest), Contains("finite jerk limit for joint 2"));
  limits.jerk[1] = 10.0;
  CHECK_THROWS_WITH(plan_double_s_via_points(q, limits, Eigen::Vector2d(0.0, 1.5), rest),
                    Contains("start velocity 1.5 of joint 2 exceeds its velocity limit 1"));
  q.setZero();
  CHECK_THROWS_AS(plan_double_s_via_points(q, limits, rest, rest), InvalidInput);
}

}  // namespace
}  // namespace trajan
