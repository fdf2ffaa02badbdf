#include "trajan/profiles/quintic.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"

using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("rest-to-rest quintic is 10-15-6 with the reference peaks and jerk integral", "[quintic]") {
  const double h = 3.0, T = 2.0;
  const auto c = quintic_coefficients<double>(0.0, h, 0, 0, 0, 0, T);
  CHECK_THAT(c[3], WithinRel(10.0 * h / std::pow(T, 3), 1e-15));
  CHECK_THAT(c[4], WithinRel(-15.0 * h / std::pow(T, 4), 1e-15));
  CHECK_THAT(c[5], WithinRel(6.0 * h / std::pow(T, 5), 1e-15));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  const PiecewisePolynomial p = quintic(zero, Eigen::VectorXd::Constant(1, h), zero, zero, zero, zero, T);
  CHECK_THAT(p.peak_abs(1)[0].value, WithinRel(15.0 * h / (8.0 * T), 1e-14));
  CHECK_THAT(p.peak_abs(2)[0].value, WithinRel(10.0 * h / (std::sqrt(3.0) * T * T), 1e-14));
  CHECK_THAT(p.peak_abs(3)[0].value, WithinRel(60.0 * h / std::pow(T, 3), 1e-14));
  // Flash & Hogan 1985: the minimum-jerk cost 720 h^2 / T^5.
  CHECK_THAT(p.integral_of_squared(3)[0], WithinRel(720.0 * h * h / std::pow(T, 5), 1e-13));
}

TEST_CASE("quintic (erratum 1) meets its six boundary conditions on 1,000 random cases", "[quintic][random]") {
  std::mt19937 rng(808);
  std::uniform_real_distribution<double> u(-5.0, 5.0), T(0.05, 10.0);
  for (int trial = 0; trial < 1000; ++trial) {
    Eigen::VectorXd q0(2), q1(2), v0(2), v1(2), a0(2), a1(2);
    for (int i = 0; i < 2; ++i) {
      q0[i] = u(rng), q1[i] = u(rng), v0[i] = u(rng), v1[i] = u(rng), a0[i] = u(rng), a1[i] = u(rng);
    }
    const double duration = T(rng);
    INFO("trial " << trial << ": T = " << duration << ", q0 = " << q0.transpose() << ", q1 = " << q1.transpose()
                  << ", v0 = " << v0.transpose() << ", v1 = " << v1.transpose() << ", a0 = " << a0.transpose()
                  << ", a1 = " << a1.transpose());
    const PiecewisePolynomial p = quintic(q0, q1, v0, v1, a0, a1, duration);
    CHECK(check_state(p, 0.0, 0, q0, 1e-12, "q0") == "");
    CHECK(check_state(p, 0.0, 1, v0, 1e-12, "v0") == "");
    CHECK(check_state(p, 0.0, 2, a0, 1e-12, "a0") == "");
    CHECK(check_state(p, duration, 0, q1, 1e-9, "q1") == "");
    CHECK(check_state(p, duration, 1, v1, 1e-9, "v1") == "");
    CHECK(check_state(p, duration, 2, a1, 1e-9, "a1") == "");
    CHECK(check_derivatives_by_finite_differences(p) == "");
  }
}
