#include "trajan/robot/kinematics.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/robots.h"
#include "trajan/lie/so3.h"

using Catch::Matchers::WithinAbs;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("two-link arm forward kinematics is the planar closed form", "[kinematics]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  const Eigen::Vector2d q(0.3, -1.1);
  const Eigen::Vector3d p = forward_kinematics(r, q).translation();
  CHECK_THAT(p.x(), WithinAbs(std::cos(0.3) + std::cos(0.3 - 1.1), 1e-15));
  CHECK_THAT(p.y(), WithinAbs(std::sin(0.3) + std::sin(0.3 - 1.1), 1e-15));
  CHECK_THAT(p.z(), WithinAbs(0.0, 1e-15));
}

TEST_CASE("PUMA 560 at q = 0: the flange of Corke's model", "[kinematics]") {
  // Corke's p560.fkine(qz): position [0.4521, -0.1500, 0.4318] (a2 + a3, -d3, d4).
  const Eigen::Vector3d p = forward_kinematics(load_shipped_robot("puma560.yaml"), Eigen::VectorXd::Zero(6)).translation();
  CHECK_THAT(p.x(), WithinAbs(0.4521, 1e-12));
  CHECK_THAT(p.y(), WithinAbs(-0.15005, 1e-12));
  CHECK_THAT(p.z(), WithinAbs(0.4318, 1e-12));
}

TEST_CASE("Jacobians against finite differences of forward kinematics (PUMA 560, 200 random q)", "[kinematics][random]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  std::mt19937 rng(1501);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = random_vector(rng, 6, 3.0), qd = random_vector(rng, 6, 1.0);
    INFO("trial " << trial << ": q = " << q.transpose() << ", qd = " << qd.transpose());
    const double h = 1e-6;
    const Eigen::Isometry3d Tp = forward_kinematics(r, q + h * qd), Tm = forward_kinematics(r, q - h * qd);
    const Eigen::Isometry3d T = forward_kinematics(r, q);
    const Eigen::Vector3d pdot = (Tp.translation() - Tm.translation()) / (2 * h);
    const Eigen::Matrix3d Rdot = (Tp.linear() - Tm.linear()) / (2 * h);
    const Eigen::Vector3d w = so3::vee(Rdot * T.linear().transpose());  // spatial angular velocity
    const Eigen::VectorXd V = geometric_jacobian(r, q) * qd;
    CHECK((V.head<3>() - pdot).norm() < 1e-8);
    CHECK((V.tail<3>() - w).norm() < 1e-8);
    // MLS spatial twist: v_s = pdot - w x p; body twist: R^T (pdot, w).
    const Eigen::VectorXd Vs = spatial_jacobian(r, q) * qd, Vb = body_jacobian(r, q) * qd;
    CHECK((Vs.head<3>() - (pdot - w.cross(T.translation()))).norm() < 1e-8);
    CHECK((Vb.head<3>() - T.linear().transpose() * pdot).norm() < 1e-8);
    CHECK((Vb.tail<3>() - T.linear().transpose() * w).norm() < 1e-8);
    const Eigen::MatrixXd Jdot = (geometric_jacobian(r, q + h * qd) - geometric_jacobian(r, q - h * qd)) / (2 * h);
    CHECK((geometric_jacobian_derivative(r, q, qd) - Jdot).norm() < 1e-7);
  }
}
