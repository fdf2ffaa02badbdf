#include "trajan/profiles/trapezoid.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"

using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("trapezoid reaches vmax only when the distance allows", "[trapezoid]") {
  // h = 10, vmax = 2, amax = 1: cruise; T = h/v + v/a = 7.
  CHECK_THAT(trapezoid(0.0, 10.0, 2.0, 1.0).duration(), WithinRel(7.0, 1e-15));
  // h = 1: triangle, T = 2 sqrt(h / a) = 2, peak v = 1 < vmax.
  const PiecewisePolynomial t = trapezoid(0.0, 1.0, 2.0, 1.0);
  CHECK_THAT(t.duration(), WithinRel(2.0, 1e-15));
  CHECK_THAT(t.peak_abs(1)[0].value, WithinRel(1.0, 1e-15));
  CHECK(t.num_segments() == 2);
}

TEST_CASE("trapezoid on 1,000 random cases is the closed-form minimum time", "[trapezoid][random]") {
  std::mt19937 rng(202);
  std::uniform_real_distribution<double> q(-10.0, 10.0), v(0.1, 10.0), a(0.1, 50.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double q0 = q(rng), q1 = q(rng), vmax = v(rng), amax = a(rng);
    INFO("trial " << trial << ": q0 = " << q0 << ", q1 = " << q1 << ", vmax = " << vmax << ", amax = " << amax);
    const PiecewisePolynomial p = trapezoid(q0, q1, vmax, amax);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    CHECK(check_state(p, p.end_time(), 0, Eigen::VectorXd::Constant(1, q1), 1e-12, "goal") == "");
    CHECK(check_state(p, p.end_time(), 1, zero, 1e-12, "goal velocity") == "");
    CHECK(check_continuity(p, 1, 1e-12) == "");
    CHECK(check_derivatives_by_finite_differences(p) == "");
    JointLimits limits = JointLimits::unlimited(1);
    limits.velocity[0] = vmax;
    limits.acceleration[0] = amax;
    CHECK(check_limits(p, limits, 2, 1e-9) == "");
    // Minimum time (written independently of the library): accelerate at amax up to min(vmax, triangle peak).
    const double h = std::abs(q1 - q0);
    const double expected = h * amax >= vmax * vmax ? h / vmax + vmax / amax : 2.0 * std::sqrt(h / amax);
    CHECK_THAT(p.duration(), WithinRel(expected, 1e-13));
  }
}
