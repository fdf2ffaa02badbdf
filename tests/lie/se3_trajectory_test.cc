#include "trajan/lie/se3_trajectory.h"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "trajan/lie/so3.h"

using namespace trajan;

TEST_CASE("SE(3) as R3 x SO(3) passes through the poses and samples unit quaternions", "[se3]") {
  const std::vector<double> t = {0.0, 1.0, 2.5};
  const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {0.3, 0.1, 0.2}, {0.5, -0.2, 0.4}};
  const std::vector<Eigen::Matrix3d> R = {Eigen::Matrix3d::Identity(), so3::exp(Eigen::Vector3d(0.0, 0.0, 1.0)),
                                          so3::exp(Eigen::Vector3d(0.5, -0.3, 2.0))};
  for (PositionInterpolation interpolation : {PositionInterpolation::kCubic, PositionInterpolation::kQuintic}) {
    const Se3Trajectory traj = Se3Trajectory::through_poses(t, p, R, interpolation);
    for (int k = 0; k < 3; ++k) {
      CHECK((traj.position.value(t[k]) - p[k]).norm() < 1e-12);
      CHECK((traj.orientation.rotation(t[k]) - R[k]).norm() < 1e-12);
    }
    CHECK(traj.position.derivative(2.5, 1).norm() < 1e-12);
    const PoseSamples s = traj.sample(100.0);
    CHECK(s.t.size() == 251);
    for (int k = 0; k < s.t.size(); ++k) {
      CHECK(std::abs(s.quaternion.row(k).norm() - 1.0) < 1e-12);
      if (k > 0) CHECK(s.quaternion.row(k).dot(s.quaternion.row(k - 1)) > 0.0);  // no sign flips
      const Eigen::Quaterniond q(s.quaternion(k, 0), s.quaternion(k, 1), s.quaternion(k, 2), s.quaternion(k, 3));
      CHECK((q.toRotationMatrix() - traj.orientation.rotation(s.t[k])).norm() < 1e-12);
    }
  }
}
