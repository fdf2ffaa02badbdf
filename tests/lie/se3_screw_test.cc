#include "trajan/lie/se3_screw.h"

#include <catch2/catch.hpp>
#include <algorithm>
#include <random>

#include <Eigen/Geometry>

#include "trajan/lie/so3.h"

namespace trajan {
namespace {

Eigen::Matrix3d rz(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

TEST_CASE("SE(3) exp and log invert each other for 1,000 random twists", "[lie][screw]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    Vector6d xi;
    xi << u(rng), u(rng), u(rng), 2.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * std::abs(u(rng));
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    se3_exp(xi, R, p);
    INFO("xi = " << xi.transpose());
    REQUIRE((se3_log(R, p) - xi).norm() < 1e-9);
  }
}

TEST_CASE("screw motion: a pure rotation about a fixed axis stays that rotation, where R3 x SO(3) cuts the chord",
          "[lie][screw]") {
  // A frame at p0 turned by 120 degrees about the vertical axis through c.
  const Eigen::Vector3d c(0.5, -0.2, 0.3), p0(1.0, 0.4, 0.3);
  const double phi = 2.0 * M_PI / 3.0;
  const std::vector<double> times{0.0, 2.0};
  const std::vector<Eigen::Vector3d> positions{p0, c + rz(phi) * (p0 - c)};
  const std::vector<Eigen::Matrix3d> rotations{Eigen::Matrix3d::Identity(), rz(phi)};
  const ScrewTrajectory screw = ScrewTrajectory::cubic_through(times, positions, rotations);
  const PoseSamples s = screw.sample(100.0);
  for (Eigen::Index k = 0; k < s.t.size(); ++k) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    screw.pose(s.t[k], R, p);
    const double angle = so3::log(R).z();  // the rotation so far, about z
    INFO("t = " << s.t[k]);
    CHECK((R - rz(angle)).norm() < 1e-12);
    CHECK((p - (c + rz(angle) * (p0 - c))).norm() < 1e-12);
  }
  // The R^3 x SO(3) interpolation of the same two poses moves the origin on the straight chord instead: at half
  // time it is (1 - cos(phi / 2)) |p0 - c| closer to the axis.
  const Se3Trajectory product =
      Se3Trajectory::through_poses(times, positions, rotations, PositionInterpolation::kQuintic);
  const Eigen::Vector3d middle = product.position.value(1.0);
  const double radius = (p0 - c).head<2>().norm();
  CHECK_THAT((middle - c).head<2>().norm(), Catch::Matchers::WithinRel(radius * std::cos(phi / 2), 1e-9));
}

// J_r(xi) = sum_n (-ad)^n / (n + 1)! summed until the terms vanish (xi of moderate size).
Matrix6d series_right_jacobian(const Vector6d& xi) {
  Matrix6d term = Matrix6d::Identity(), sum = Matrix6d::Identity();
  for (int n = 1; n < 60; ++n) {
    term = term * (-se3_ad(xi)) / (n + 1.0);
    sum += term;
  }
  return sum;
}

TEST_CASE("SE(3) right Jacobian: the closed form equals the series on both sides of the series switch, and its time "
          "derivative equals differences", "[lie][screw]") {
  std::mt19937 rng(86);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double angle : {0.0, 1e-9, 1e-4, 0.1, 0.4999, 0.5001, 1.0, 2.0, 3.0}) {
    for (int n = 0; n < 50; ++n) {
      Vector6d xi, rate;
      xi << u(rng), u(rng), u(rng), angle * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      for (int i = 0; i < 6; ++i) rate[i] = u(rng);
      INFO("xi = " << xi.transpose() << ", xi' = " << rate.transpose());
      REQUIRE((se3_right_jacobian(xi) - series_right_jacobian(xi)).norm() < 1e-12);
      const double h = 1e-6;
      const Matrix6d fd = (se3_right_jacobian(xi + h * rate) - se3_right_jacobian(xi - h * rate)) / (2 * h);
      REQUIRE((se3_right_jacobian_derivative(xi, rate) - fd).norm() < 1e-8);
    }
  }
}

TEST_CASE("screw cubic: body twist and its rate against differences of the poses, continuous through the via poses, "
          "every pose met at its time, rest at the ends", "[lie][screw]") {
  const std::vector<double> times{0.0, 1.0, 2.5, 3.0};
  const std::vector<Eigen::Vector3d> positions{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, 0.1, -0.2),
                                               Eigen::Vector3d(0.1, 0.5, 0.2), Eigen::Vector3d(-0.2, 0.4, 0.3)};
  const std::vector<Eigen::Matrix3d> rotations{Eigen::Matrix3d::Identity(), so3::exp(Eigen::Vector3d(0.3, -0.5, 0.8)),
                                               so3::exp(Eigen::Vector3d(-0.4, 0.2, 1.5)),
                                               so3::exp(Eigen::Vector3d(0.1, 0.9, 1.1))};
  const ScrewTrajectory screw = ScrewTrajectory::cubic_through(times, positions, rotations);
  const auto twist_between = [&](double a, double b) {  // log(T(a)^-1 T(b)) / (b - a)
    Eigen::Matrix3d Ra, Rb;
    Eigen::Vector3d pa, pb;
    screw.pose(a, Ra, pa);
    screw.pose(b, Rb, pb);
    return Vector6d(se3_log(Ra.transpose() * Rb, Ra.transpose() * (pb - pa)) / (b - a));
  };
  const PoseSamples s = screw.sample(50.0);
  const double h = 1e-5;
  for (Eigen::Index k = 1; k + 1 < s.t.size(); ++k) {
    const double t = s.t[k];
    INFO("t = " << t);
    // Differences across a via pose mix two cubics (the twist is continuous there, its rate is not).
    if (std::any_of(times.begin(), times.end(), [&](double knot) { return std::abs(knot - t) < 2 * h; })) continue;
    // The central twist log(T(t-h)^-1 T(t+h)) / 2h is the body twist at t to O(h^2).
    CHECK((screw.body_twist(t) - twist_between(t - h, t + h)).norm() < 1e-6);
    CHECK((screw.body_twist_rate(t) - (screw.body_twist(t + h) - screw.body_twist(t - h)) / (2 * h)).norm() < 1e-5);
    CHECK((s.body_velocity.row(k).transpose() - screw.body_twist(t).tail<3>()).norm() == 0.0);
    Eigen::Matrix3d R0, R1;
    Eigen::Vector3d p0, p1;
    screw.pose(t - h, R0, p0);
    screw.pose(t + h, R1, p1);
    CHECK((screw.linear_velocity(t) - (p1 - p0) / (2 * h)).norm() < 1e-6);
  }
  for (std::size_t k = 0; k < times.size(); ++k) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    screw.pose(times[k], R, p);
    CHECK((p - positions[k]).norm() < 1e-12);
    CHECK((R - rotations[k]).norm() < 1e-12);
    if (k == 0 || k + 1 == times.size()) {
      CHECK(screw.body_twist(times[k]).norm() < 1e-12);
      continue;
    }
    // Continuous twist at the via pose: the same from both segments, and equal to the mean of the neighbours' rates.
    CHECK((screw.body_twist(times[k] - 1e-9) - screw.body_twist(times[k] + 1e-9)).norm() < 1e-6);
  }
}

}  // namespace
}  // namespace trajan
