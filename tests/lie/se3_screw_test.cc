#include "trajan/lie/se3_screw.h"

#include <catch2/catch.hpp>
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
    const Twist xi{Eigen::Vector3d(u(rng), u(rng), u(rng)), 2.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized() * std::abs(u(rng))};
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    se3_exp(xi, R, p);
    const Twist back = se3_log(R, p);
    INFO("v = " << xi.linear.transpose() << " omega = " << xi.angular.transpose());
    REQUIRE((back.angular - xi.angular).norm() < 1e-9);
    REQUIRE((back.linear - xi.linear).norm() < 1e-9);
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
  const ScrewTrajectory screw = ScrewTrajectory::through_poses(times, positions, rotations);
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

TEST_CASE("screw motion: velocities against central differences, continuity and rest at every pose", "[lie][screw]") {
  const std::vector<double> times{0.0, 1.0, 2.5};
  const std::vector<Eigen::Vector3d> positions{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, 0.1, -0.2),
                                               Eigen::Vector3d(0.1, 0.5, 0.2)};
  const std::vector<Eigen::Matrix3d> rotations{
      Eigen::Matrix3d::Identity(), so3::exp(Eigen::Vector3d(0.3, -0.5, 0.8)), so3::exp(Eigen::Vector3d(-0.4, 0.2, 1.5))};
  const ScrewTrajectory screw = ScrewTrajectory::through_poses(times, positions, rotations);
  const PoseSamples s = screw.sample(50.0);
  const double h = 1e-6;
  for (Eigen::Index k = 1; k + 1 < s.t.size(); ++k) {
    Eigen::Matrix3d R0, R1, R;
    Eigen::Vector3d p0, p1, p;
    const double t = s.t[k];
    screw.pose(t - h, R0, p0);
    screw.pose(t + h, R1, p1);
    screw.pose(t, R, p);
    INFO("t = " << t);
    CHECK((screw.linear_velocity(t) - (p1 - p0) / (2 * h)).norm() < 1e-6);
    const Eigen::Vector3d omega_body = so3::log(R0.transpose() * R1) / (2 * h);
    CHECK((s.body_velocity.row(k).transpose() - omega_body).norm() < 1e-6);
  }
  for (double t : times) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    screw.pose(t, R, p);
    const std::size_t k = static_cast<std::size_t>(std::find(times.begin(), times.end(), t) - times.begin());
    CHECK((p - positions[k]).norm() < 1e-12);
    CHECK((R - rotations[k]).norm() < 1e-12);
    CHECK(screw.linear_velocity(t).norm() < 1e-12);
  }
}

}  // namespace
}  // namespace trajan
