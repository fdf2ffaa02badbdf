#include "trajan/profiles/lfpb.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("LFPB blend time (5.1.3) and its lower bound on the acceleration (5.1.4)", "[lfpb]") {
  // h = 1 over 2 s with |qdd_b| = 2: t_b = 1 - sqrt(16 - 8) / 4.
  CHECK_THAT(lfpb_blend_time(1.0, 2.0, 2.0), WithinRel(1.0 - std::sqrt(8.0) / 4.0, 1e-15));
  // Equality in (5.1.4): 4 h / td^2 = 1, so the linear part vanishes and t_b = td / 2.
  const PiecewisePolynomial triangle = lfpb(0.0, 1.0, 2.0, 1.0);
  CHECK(triangle.num_segments() == 2);
  CHECK_THAT(triangle.value(2.0)[0], WithinRel(1.0, 1e-15));
  CHECK_THROWS_WITH(lfpb(0.0, 1.0, 2.0, 0.99), Contains("below 4|h|/td^2 = 1 (5.1.4)"));
  CHECK_THROWS_WITH(lfpb(0.0, 1.0, -2.0, 1.0), Contains("duration -2 s must be positive"));
}

TEST_CASE("LFPB with a very high blend acceleration: t_b ~ |h| / (|qdd_b| td) or a clear error", "[lfpb]") {
  // (5.1.3) in its difference form cancels to t_b = 0 here; 1 - sqrt(1 - r) ~ r / 2 with r = 4|h| / (|qdd_b| td^2).
  CHECK_THAT(lfpb_blend_time(1.0, 2.0, 1e20), WithinRel(5e-21, 1e-12));
  const PiecewisePolynomial fast = lfpb(0.0, 1.0, 2.0, 1e6);  // t_b = 5e-7 s is resolved at t = 2 s
  CHECK_THAT(fast.derivative(2.0, 1)[0], WithinAbs(0.0, 1e-9));
  // The same blend at t = 1000 s: an ulp of t (1.1e-13 s) moves the end velocity by 1e6 ulp, above rounding.
  CHECK_THROWS_WITH(lfpb(0.0, 1.0, 2.0, 1e6, 1000.0), Contains("too short for the time axis"));
  CHECK_THROWS_WITH(lfpb(0.0, 1.0, 2.0, 1e60), Contains("the blend at t = 0 s lasts 5e-61 s"));
}

TEST_CASE("LFPB on 1,000 random cases", "[lfpb][random]") {
  std::mt19937 rng(303);
  std::uniform_real_distribution<double> q(-10.0, 10.0), td(0.1, 10.0), margin(1.0, 20.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double q0 = q(rng), q1 = q(rng), duration = td(rng);
    const double ab = margin(rng) * 4.0 * std::abs(q1 - q0) / (duration * duration);
    INFO("trial " << trial << ": q0 = " << q0 << ", q1 = " << q1 << ", td = " << duration << ", ab = " << ab);
    const PiecewisePolynomial p = lfpb(q0, q1, duration, ab);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    CHECK_THAT(p.duration(), WithinRel(duration, 1e-14));
    CHECK(check_state(p, 0.0, 0, Eigen::VectorXd::Constant(1, q0), 1e-12, "start") == "");
    CHECK(check_state(p, duration, 0, Eigen::VectorXd::Constant(1, q1), 1e-12, "goal") == "");
    CHECK(check_state(p, duration, 1, zero, 1e-12, "goal velocity") == "");
    CHECK(check_continuity(p, 1, 1e-10) == "");
    CHECK(check_derivatives_by_finite_differences(p) == "");
    JointLimits limits = JointLimits::unlimited(1);
    limits.acceleration[0] = ab;
    CHECK(check_limits(p, limits, 2, 1e-9) == "");
  }
}
