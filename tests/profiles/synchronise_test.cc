#include "trajan/profiles/synchronise.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"
#include "trajan/profiles/double_s.h"
#include "trajan/profiles/trapezoid.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("synchronised double-S on 1,000 random 6-joint moves", "[synchronise][random]") {
  std::mt19937 rng(1101);
  std::uniform_real_distribution<double> q(-3.0, 3.0), v(0.5, 3.0), a(1.0, 10.0), j(5.0, 100.0);
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q0(6), q1(6);
    JointLimits limits = JointLimits::unlimited(6);
    for (int i = 0; i < 6; ++i) {
      q0[i] = q(rng), q1[i] = q(rng);
      limits.velocity[i] = v(rng), limits.acceleration[i] = a(rng), limits.jerk[i] = j(rng);
    }
    if (trial % 10 == 0) q1[2] = q0[2];  // a joint that does not move
    INFO("trial " << trial << ": q0 = " << q0.transpose() << ", q1 = " << q1.transpose() << "\nv "
                  << limits.velocity.transpose() << "\na " << limits.acceleration.transpose() << "\nj "
                  << limits.jerk.transpose());
    double slowest = 0.0;
    const auto profile = [&](int i, double from, double to) {
      const PiecewisePolynomial own = double_s(plan_double_s({.q0 = from, .q1 = to, .vmax = limits.velocity[i],
                                                              .amax = limits.acceleration[i],
                                                              .jmax = limits.jerk[i]}));
      slowest = std::max(slowest, own.duration());
      return own;
    };
    const PiecewisePolynomial p = synchronised_move(q0, q1, profile);
    CHECK_THAT(p.duration(), WithinRel(slowest, 1e-12));
    CHECK(check_state(p, 0.0, 0, q0, 1e-12, "start") == "");
    CHECK(check_state(p, p.end_time(), 0, q1, 1e-11, "goal") == "");
    for (int order : {1, 2}) {
      CHECK(check_state(p, 0.0, order, Eigen::VectorXd::Zero(6), 1e-11, "start at rest") == "");
      CHECK(check_state(p, p.end_time(), order, Eigen::VectorXd::Zero(6), 1e-9, "goal at rest") == "");
    }
    CHECK(check_continuity(p, 2, 1e-9) == "");
    CHECK(check_limits(p, limits, 3, 1e-9) == "");
  }
}

TEST_CASE("stopping at every waypoint honours the waypoint times", "[synchronise]") {
  Eigen::MatrixXd q(3, 2);
  q << 0, 0, 1, 2, 1, -1;
  const auto profile = [](int, double a, double b) { return trapezoid(a, b, 1.0, 1.0); };
  const PiecewisePolynomial free = stop_at_every_waypoint(q, profile, std::nullopt);
  CHECK_THAT(free.duration(), WithinRel(trapezoid_duration(2.0, 1, 1) + trapezoid_duration(3.0, 1, 1), 1e-14));
  const PiecewisePolynomial timed = stop_at_every_waypoint(q, profile, std::vector<double>{1.0, 5.0, 10.0});
  CHECK(timed.start_time() == 1.0);
  CHECK_THAT(timed.end_time(), WithinRel(10.0, 1e-14));
  CHECK(check_state(timed, 5.0, 0, Eigen::Vector2d(1, 2), 1e-12, "via") == "");
  CHECK_THROWS_WITH(stop_at_every_waypoint(q, profile, std::vector<double>{0.0, 1.0, 10.0}),
                    Contains("waypoints[1].t = 1 s is too early: the profile needs 3 s"));
}
