#include "trajan/profiles/bang_bang.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"

using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("bang-bang reference: T = 2 sqrt(h / amax), switch at T / 2 (erratum 5)", "[bang-bang]") {
  const PiecewisePolynomial p = bang_bang(1.0, -3.0, 4.0);
  CHECK_THAT(p.duration(), WithinRel(2.0, 1e-15));
  CHECK_THAT(p.derivative(0.5, 2)[0], WithinRel(-4.0, 1e-15));  // sign of the displacement
  CHECK_THAT(p.derivative(1.5, 2)[0], WithinRel(4.0, 1e-15));
  CHECK_THAT(p.peak_abs(1)[0].value, WithinRel(4.0, 1e-15));    // sqrt(|h| amax)
  CHECK_THROWS_AS(bang_bang(1.0, 1.0, 1.0), InvalidInput);
  CHECK_THROWS_AS(bang_bang(0.0, 1.0, -1.0), InvalidInput);
}

TEST_CASE("bang-bang on 1,000 random cases", "[bang-bang][random]") {
  std::mt19937 rng(101);
  std::uniform_real_distribution<double> q(-10.0, 10.0), a(0.1, 50.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double q0 = q(rng), q1 = q(rng), amax = a(rng);
    INFO("trial " << trial << ": q0 = " << q0 << ", q1 = " << q1 << ", amax = " << amax);
    const PiecewisePolynomial p = bang_bang(q0, q1, amax);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    CHECK(check_state(p, 0.0, 0, Eigen::VectorXd::Constant(1, q0), 1e-12, "start") == "");
    CHECK(check_state(p, p.end_time(), 0, Eigen::VectorXd::Constant(1, q1), 1e-12, "goal") == "");
    CHECK(check_state(p, 0.0, 1, zero, 1e-12, "start velocity") == "");
    CHECK(check_state(p, p.end_time(), 1, zero, 1e-12, "goal velocity") == "");
    CHECK(check_continuity(p, 1, 1e-12) == "");
    CHECK(check_derivatives_by_finite_differences(p) == "");
    JointLimits limits = JointLimits::unlimited(1);
    limits.acceleration[0] = amax;
    CHECK(check_limits(p, limits, 2, 1e-9) == "");
    CHECK_THAT(p.duration(), WithinRel(2.0 * std::sqrt(std::abs(q1 - q0) / amax), 1e-14));
  }
}
