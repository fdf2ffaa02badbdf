#include "trajan/profiles/cubic.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"

using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("rest-to-rest cubic has the reference peaks 1.5 h/T, 6 h/T^2, 12 h/T^3", "[cubic]") {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1), h = Eigen::VectorXd::Constant(1, 3.0);
  const PiecewisePolynomial p = cubic(zero, h, zero, zero, 2.0);
  CHECK_THAT(p.peak_abs(1)[0].value, WithinRel(1.5 * 3.0 / 2.0, 1e-15));
  CHECK_THAT(p.peak_abs(2)[0].value, WithinRel(6.0 * 3.0 / 4.0, 1e-15));
  CHECK_THAT(p.peak_abs(3)[0].value, WithinRel(12.0 * 3.0 / 8.0, 1e-15));
}

TEST_CASE("cubic meets its four boundary conditions on 1,000 random cases", "[cubic][random]") {
  std::mt19937 rng(707);
  std::uniform_real_distribution<double> u(-5.0, 5.0), T(0.05, 10.0);
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q0(3), q1(3), v0(3), v1(3);
    for (int i = 0; i < 3; ++i) q0[i] = u(rng), q1[i] = u(rng), v0[i] = u(rng), v1[i] = u(rng);
    const double duration = T(rng);
    INFO("trial " << trial << ": T = " << duration << ", q0 = " << q0.transpose() << ", q1 = " << q1.transpose()
                  << ", v0 = " << v0.transpose() << ", v1 = " << v1.transpose());
    const PiecewisePolynomial p = cubic(q0, q1, v0, v1, duration);
    CHECK(check_state(p, 0.0, 0, q0, 1e-12, "q0") == "");
    CHECK(check_state(p, 0.0, 1, v0, 1e-12, "v0") == "");
    CHECK(check_state(p, duration, 0, q1, 1e-10, "q1") == "");
    CHECK(check_state(p, duration, 1, v1, 1e-10, "v1") == "");
    CHECK(check_derivatives_by_finite_differences(p) == "");
  }
}
