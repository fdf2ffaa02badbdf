#include "trajan/profiles/quintic_spline.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/profiles/hermite_spline.h"

using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("multipoint quintic on 1,000 random cases: interpolates, C4, clamped ends", "[quintic-spline][random]") {
  std::mt19937 rng(1001);
  std::uniform_real_distribution<double> u(-3.0, 3.0), d(0.2, 3.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const int knots = 2 + trial % 6, joints = 1 + trial % 2;
    std::vector<double> t{0.0};
    Eigen::MatrixXd q(knots, joints);
    for (int k = 1; k < knots; ++k) t.push_back(t.back() + d(rng));
    for (int k = 0; k < knots; ++k) {
      for (int i = 0; i < joints; ++i) q(k, i) = u(rng);
    }
    Eigen::VectorXd v0 = Eigen::VectorXd::Constant(joints, u(rng)), a0 = Eigen::VectorXd::Constant(joints, u(rng));
    Eigen::VectorXd v1 = Eigen::VectorXd::Zero(joints), a1 = Eigen::VectorXd::Constant(joints, u(rng));
    INFO("trial " << trial << "\nq =\n" << q << "\nv0 " << v0.transpose() << " a0 " << a0.transpose());
    const PiecewisePolynomial p = quintic_spline(t, q, SplineEnds::kClamped, v0, a0, v1, a1);
    for (int k = 0; k < knots; ++k) CHECK(check_state(p, t[k], 0, q.row(k).transpose(), 1e-10, "waypoint") == "");
    CHECK(check_state(p, 0.0, 1, v0, 1e-10, "v0") == "");
    CHECK(check_state(p, 0.0, 2, a0, 1e-10, "a0") == "");
    CHECK(check_state(p, t.back(), 1, v1, 1e-9, "v1") == "");
    CHECK(check_state(p, t.back(), 2, a1, 1e-9, "a1") == "");
    CHECK(check_continuity(p, 4, 1e-8) == "");
    CHECK(check_derivatives_by_finite_differences(p) == "");
  }
}

TEST_CASE("the C4 quintic spline minimises the squared jerk among quintic interpolants", "[quintic-spline]") {
  std::mt19937 rng(1002);
  const std::vector<double> t = {0.0, 1.0, 2.5, 3.0, 4.5};
  Eigen::MatrixXd q(5, 1);
  q << 0.0, 1.0, -0.5, 0.3, 2.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  const PiecewisePolynomial best = quintic_spline(t, q, SplineEnds::kClamped, zero, zero, zero, zero);
  const double cost = best.integral_of_squared(3)[0];
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::VectorXd> qs, vs, as;
    for (int k = 0; k < 5; ++k) {
      const bool end = (k == 0 || k == 4);
      qs.push_back(q.row(k).transpose());
      vs.push_back(best.derivative(t[k], 1) + Eigen::VectorXd::Constant(1, end ? 0.0 : noise(rng)));
      as.push_back(best.derivative(t[k], 2) + Eigen::VectorXd::Constant(1, end ? 0.0 : noise(rng)));
    }
    CHECK(hermite_segments(2, t, qs, vs, as).integral_of_squared(3)[0] > cost);
  }
}
