#include "trajan/lie/so3_trajectory.h"

#include <catch2/catch.hpp>
#include <random>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using namespace trajan;

TEST_CASE("the notes' cubic on SO(3): a and b of the worked example", "[so3-trajectory]") {
  const Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity(), R1 = so3::exp(Eigen::Vector3d(0.6, 0.4, 0.4));
  const So3Trajectory traj = So3Trajectory::cubic({0.0, 1.0}, {R0, R1},
                                                  {Eigen::Vector3d(0.5, 0.1, 0.1), Eigen::Vector3d(0.2, 0.2, 0.5)});
  const Eigen::Vector3d a(-0.4312, -0.6080, -0.1952), b(0.5312, 0.9080, 0.4952);
  for (int i = 0; i < 3; ++i) {
    const auto c = traj.exponential_coordinates().coefficients(0, i);
    CHECK_THAT(c[3], WithinAbs(a[i], 5e-5));
    CHECK_THAT(c[2], WithinAbs(b[i], 5e-5));
    CHECK_THAT(c[1], WithinAbs(Eigen::Vector3d(0.5, 0.1, 0.1)[i], 1e-15));
  }
  CHECK((traj.rotation(1.0) - R1).norm() < 1e-14);
  CHECK((traj.body_velocity(1.0) - Eigen::Vector3d(0.2, 0.2, 0.5)).norm() < 1e-14);
}

TEST_CASE("SO(3) cubic through several orientations on 1,000 random cases", "[so3-trajectory][random]") {
  std::mt19937 rng(1301);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> d(0.3, 2.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const int knots = 2 + trial % 5;
    std::vector<double> t{0.0};
    std::vector<Eigen::Matrix3d> R;
    for (int k = 0; k < knots; ++k) {
      if (k > 0) t.push_back(t.back() + d(rng));
      R.push_back(so3::exp(Eigen::Vector3d(n(rng), n(rng), n(rng))));
    }
    const Eigen::Vector3d w0(n(rng), n(rng), n(rng)), w1(n(rng), n(rng), n(rng));
    INFO("trial " << trial << ", " << knots << " orientations");
    const So3Trajectory traj = So3Trajectory::cubic_through(t, R, w0, w1);
    for (int k = 0; k < knots; ++k) CHECK((traj.rotation(t[k]) - R[k]).norm() < 1e-12);
    CHECK((traj.body_velocity(0.0) - w0).norm() < 1e-12);
    CHECK((traj.body_velocity(t.back()) - w1).norm() < 1e-11);
    const PiecewisePolynomial& r = traj.exponential_coordinates();
    for (int k = 1; k + 1 < knots; ++k) {  // omega continuous at the via points
      const Eigen::Vector3d before = so3::right_jacobian(r.derivative_on_segment(k - 1, t[k], 0)) *
                                     r.derivative_on_segment(k - 1, t[k], 1);
      CHECK((before - traj.body_velocity(t[k])).norm() < 1e-11);
    }
    // Velocity and acceleration against finite differences of the rotation and of the velocity.
    const double h = 1e-6;
    for (int k = 0; k + 1 < knots; ++k) {
      const double s = 0.5 * (t[k] + t[k + 1]);
      const Eigen::Matrix3d Rdot = (traj.rotation(s + h) - traj.rotation(s - h)) / (2 * h);
      CHECK((so3::vee(traj.rotation(s).transpose() * Rdot) - traj.body_velocity(s)).norm() < 1e-7);
      const Eigen::Vector3d alpha = (traj.body_velocity(s + h) - traj.body_velocity(s - h)) / (2 * h);
      CHECK((alpha - traj.body_acceleration(s)).norm() < 1e-6);
    }
  }
}

TEST_CASE("SO(3) trajectory rejects non-rotations", "[so3-trajectory]") {
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(0, 0) = 2.0;
  CHECK_THROWS_WITH(So3Trajectory::cubic_through({0.0, 1.0}, {Eigen::Matrix3d::Identity(), bad},
                                                 Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
                    Contains("orientation 1 is not a rotation matrix"));
}
