#include "trajan/lie/so3.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using Catch::Matchers::WithinAbs;
using namespace trajan;

namespace {

Eigen::Vector3d random_vector(std::mt19937& rng, double norm) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return norm * v.normalized();
}

// Angles across the whole range, with extra weight near 0 and near pi where the closed forms fail.
double random_angle(std::mt19937& rng, int trial) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  switch (trial % 4) {
    case 0: return std::pow(10.0, -12 * u(rng));           // tiny
    case 1: return M_PI - std::pow(10.0, -10 * u(rng));    // just below pi
    case 2: return 0.05 + 0.1 * u(rng);                    // across the series switch at 0.1
    default: return M_PI * u(rng);
  }
}

}  // namespace

TEST_CASE("hat and vee are inverse, hat is the cross product", "[so3]") {
  const Eigen::Vector3d a(0.3, -1.2, 2.0), b(1.0, 0.5, -0.7);
  CHECK((so3::hat(a) * b - a.cross(b)).norm() < 1e-15);
  CHECK((so3::vee(so3::hat(a)) - a).norm() < 1e-15);
}

TEST_CASE("exp gives rotations and log inverts it for 1,000 random angles up to pi", "[so3][random]") {
  std::mt19937 rng(1201);
  for (int trial = 0; trial < 1000; ++trial) {
    const double angle = random_angle(rng, trial);
    const Eigen::Vector3d r = random_vector(rng, angle);
    INFO("trial " << trial << ": r = " << r.transpose() << " (angle " << angle << ")");
    const Eigen::Matrix3d R = so3::exp(r);
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-14);
    CHECK_THAT(R.determinant(), WithinAbs(1.0, 1e-14));
    const Eigen::Vector3d back = so3::log(R);
    // Within 1e-7 of pi the axis is only as good as sqrt(eps); elsewhere to rounding.
    const double tolerance = (M_PI - angle < 1e-7) ? 1e-7 : 1e-12;
    CHECK((so3::exp(back) - R).norm() < 1e-13);
    if (M_PI - angle > 1e-9) CHECK((back - r).norm() < tolerance * std::max(1.0, angle));
  }
}

TEST_CASE("A(r) is the right Jacobian: omega = (R^T Rdot)^v = A(r) rdot, checked by finite differences",
          "[so3][random]") {
  std::mt19937 rng(1202);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector3d r = random_vector(rng, random_angle(rng, trial) * 0.999);
    const Eigen::Vector3d rdot = random_vector(rng, 1.0);
    INFO("trial " << trial << ": r = " << r.transpose() << ", rdot = " << rdot.transpose());
    const double h = 1e-6;
    const Eigen::Matrix3d Rdot = (so3::exp(r + h * rdot) - so3::exp(r - h * rdot)) / (2 * h);
    const Eigen::Vector3d omega = so3::vee(so3::exp(r).transpose() * Rdot);
    CHECK((so3::right_jacobian(r) * rdot - omega).norm() < 1e-8);
    CHECK((so3::right_jacobian_inverse(r) * so3::right_jacobian(r) - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    const Eigen::Matrix3d Adot = (so3::right_jacobian(r + h * rdot) - so3::right_jacobian(r - h * rdot)) / (2 * h);
    CHECK((so3::right_jacobian_derivative(r, rdot) - Adot).norm() < 1e-8);
  }
}

TEST_CASE("the notes' SO(3) example: A^-1(r(1)) omega_1 (erratum 6)", "[so3]") {
  const Eigen::Vector3d v = so3::right_jacobian_inverse(Eigen::Vector3d(0.6, 0.4, 0.4)) * Eigen::Vector3d(0.2, 0.2, 0.5);
  CHECK_THAT(v[0], WithinAbs(0.26877, 5e-6));
  CHECK_THAT(v[1], WithinAbs(0.09202, 5e-6));
  CHECK_THAT(v[2], WithinAbs(0.50483, 5e-6));
}
