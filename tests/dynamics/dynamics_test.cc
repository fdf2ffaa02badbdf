#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <random>

#include "support/robots.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/forward_dynamics.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/coriolis_matrix.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/dynamics/workspace.h"
#include "trajan/robot/kinematics.h"

using Catch::Matchers::WithinAbs;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("PUMA 560 gravity torques equal Corke's gravload", "[dynamics]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  const Eigen::VectorXd g0 = gravity_torques(r, Eigen::VectorXd::Zero(6));
  const double expected0[6] = {0, 37.4837, 0.2489, 0, 0, 0};
  Eigen::VectorXd q(6);
  q << 0, M_PI / 4, M_PI, 0, M_PI / 4, 0;
  const Eigen::VectorXd g1 = gravity_torques(r, q);
  const double expected1[6] = {0, 31.6399, 6.0351, 0, 0.0283, 0};
  for (int i = 0; i < 6; ++i) {
    CHECK_THAT(g0[i], WithinAbs(expected0[i], 5e-5));
    CHECK_THAT(g1[i], WithinAbs(expected1[i], 5e-5));
  }
}

TEST_CASE("two-link arm: M and N are the textbook closed forms", "[dynamics]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  const Eigen::Vector2d q(0.4, 1.3);
  const Eigen::MatrixXd M = mass_matrix(r, q);
  const double c2 = std::cos(q[1]), g = 9.81;
  CHECK_THAT(M(0, 0), WithinAbs(1.5 + c2, 1e-14));
  CHECK_THAT(M(0, 1), WithinAbs(0.25 + 0.5 * c2, 1e-14));
  CHECK_THAT(M(1, 1), WithinAbs(0.25, 1e-14));
  const Eigen::VectorXd N = gravity_torques(r, q);
  CHECK_THAT(N[0], WithinAbs(1.5 * g * std::cos(q[0]) + 0.5 * g * std::cos(q[0] + q[1]), 1e-13));
  CHECK_THAT(N[1], WithinAbs(0.5 * g * std::cos(q[0] + q[1]), 1e-13));
}

TEST_CASE("M, C, N, RNEA and the regressor agree (PUMA 560 and two-link, 200 random states each)",
          "[dynamics][random]") {
  for (const char* name : {"puma560.yaml", "twolink.yaml"}) {
    Robot r = load_shipped_robot(name);
    // Torque offsets are part of the joint's equation: RNEA, M, C, N + joint side and the forward dynamics agree.
    for (int i = 0; i < r.num_joints(); ++i) r.links[i].torque_offset = 0.1 * (i + 1) * (i % 2 ? -1 : 1);
    const int n = r.num_joints();
    std::mt19937 rng(1601);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 2.0),
                            qdd = random_vector(rng, n, 5.0);
      INFO(name << " trial " << trial << ": q = " << q.transpose() << ", qd = " << qd.transpose());
      const Eigen::MatrixXd M = mass_matrix(r, q);
      CHECK((M - M.transpose()).norm() < 1e-14 * M.norm());
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff() > 0.0);
      const Eigen::MatrixXd C = coriolis_matrix(r, q, qd);
      const Eigen::VectorXd tau = inverse_dynamics(r, q, qd, qdd);
      // RNEA = M qdd + C qd + N + friction.
      const Eigen::VectorXd sum = M * qdd + C * qd + gravity_torques(r, q) + joint_side_torques(r, qd);
      CHECK((tau - sum).norm() < 1e-10 * std::max(1.0, tau.norm()));
      // Mdot - 2C is skew-symmetric, with Mdot by central differences along qd.
      const double h = 1e-6;
      const Eigen::MatrixXd Mdot = (mass_matrix(r, q + h * qd) - mass_matrix(r, q - h * qd)) / (2 * h);
      const Eigen::MatrixXd S = Mdot - 2 * C;
      CHECK((S + S.transpose()).norm() < 1e-7 * std::max(1.0, Mdot.norm()));
      // Y pi = RNEA.
      Eigen::VectorXd offsets(n);
      for (int i = 0; i < n; ++i) offsets[i] = r.links[i].torque_offset;
      CHECK((regressor(r, q, qd, qdd) * parameter_vector(r) + offsets - tau).norm() < 1e-10 * std::max(1.0, tau.norm()));
      // Forward dynamics inverts inverse dynamics.
      CHECK((forward_dynamics(r, q, qd, tau) - qdd).norm() < 1e-9 * std::max(1.0, qdd.norm()));
    }
  }
}

TEST_CASE("the recursive Coriolis matrix equals the Christoffel symbols', C qd by Newton-Euler their product (PUMA "
          "560, two-link, Panda URDF; 300 random states each)", "[dynamics][random]") {
  // The reference straight from the definition, C_ij = sum_k (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k / 2, with
  // dM/dq exact (forward-mode differentiation of the mass matrix).
  for (const char* name : {"puma560.yaml", "twolink.yaml", "panda.urdf"}) {
    Robot r = load_shipped_robot(name);
    for (int i = 0; i < r.num_joints(); ++i) r.links[i].armature += 0.05 * (i + 1);  // no Coriolis part
    const int n = r.num_joints();
    std::mt19937 rng(2021);
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::VectorXd q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 2.0);
      const std::vector<Eigen::MatrixXd> dM = mass_matrix_derivatives(r, q);
      const Eigen::MatrixXd christoffel = christoffel_coriolis(dM, qd);
      const Eigen::MatrixXd C = coriolis_matrix(r, q, qd);
      CHECK((coriolis_torques(r, q, qd) - christoffel * qd).norm() <= 1e-10 * std::max(1.0, (christoffel * qd).norm()));
      INFO(name << " trial " << trial << ": q = " << q.transpose() << ", qd = " << qd.transpose() << "\nrecursive\n"
                << C << "\nChristoffel\n" << christoffel);
      CHECK((C - christoffel).norm() <= 1e-10 * std::max(1.0, christoffel.norm()));
    }
  }
}

TEST_CASE("forward dynamics by the articulated-body algorithm equals M^-1 (tau - h) to 1e-10 (PUMA 560, two-link, "
          "Panda URDF; 500 random states each)",
          "[dynamics][random]") {
  for (const char* name : {"puma560.yaml", "twolink.yaml", "panda.urdf"}) {
    const Robot r = with_joint_losses(load_shipped_robot(name));
    const int n = r.num_joints();
    std::mt19937 rng(2201);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::VectorXd q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 3.0),
                            tau = random_vector(rng, n, 50.0);
      INFO(name << " trial " << trial << ": q = " << q.transpose() << ", qd = " << qd.transpose()
                << ", tau = " << tau.transpose());
      const Eigen::VectorXd h = inverse_dynamics(r, q, qd, Eigen::VectorXd::Zero(n));
      const Eigen::VectorXd reference = mass_matrix(r, q).llt().solve(tau - h);
      CHECK((forward_dynamics(r, q, qd, tau) - reference).norm() <= 1e-10 * std::max(1.0, reference.norm()));
    }
  }
}

TEST_CASE("parameters round-trip through with_parameters", "[dynamics]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  const Eigen::VectorXd pi = parameter_vector(r);
  CHECK((parameter_vector(with_parameters(r, pi)) - pi).norm() < 1e-14);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -1.0, 1.0);
  CHECK((mass_matrix(r, pi, q) - mass_matrix(r, q)).norm() < 1e-14);
}

TEST_CASE("workspace dynamics: Mt xdd + Ct xd + Nt = J^-T tau (two-link arm)", "[dynamics]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  std::mt19937 rng(1701);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q = random_vector(rng, 2, 3.0);
    if (std::abs(std::sin(q[1])) < 0.2) continue;  // stay away from the elbow singularity
    const Eigen::VectorXd qd = random_vector(rng, 2, 2.0), qdd = random_vector(rng, 2, 5.0);
    const TaskAxes axes{0, 1};
    const TaskState s = task_state(r, axes, q, qd);
    const WorkspaceDynamics w = workspace_dynamics(r, axes, q, qd);
    const Eigen::VectorXd xdd = s.J * qdd + s.Jdot * qd;
    const Eigen::VectorXd lhs = w.M * xdd + w.C * s.xd + w.N;
    const Eigen::VectorXd rhs = s.J.transpose().partialPivLu().solve(inverse_dynamics(r, q, qd, qdd));
    CHECK((lhs - rhs).norm() < 1e-9 * std::max(1.0, rhs.norm()));
    CHECK((w.M - w.M.transpose()).norm() < 1e-10 * w.M.norm());  // Property 1
  }
}

TEST_CASE("URDF and DH PUMA 560 give the same kinematics and torques", "[dynamics][urdf]") {
  // URDF has no rotor inertia: compare with the YAML robot's armature removed.
  Robot dh = load_shipped_robot("puma560.yaml");
  for (Link& l : dh.links) l.armature = 0.0;
  const Robot urdf = load_shipped_robot("puma560.urdf");
  REQUIRE(urdf.num_joints() == 6);
  std::mt19937 rng(1801);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = random_vector(rng, 6, 3.0), qd = random_vector(rng, 6, 2.0),
                          qdd = random_vector(rng, 6, 5.0);
    INFO("trial " << trial << ": q = " << q.transpose());
    CHECK((forward_kinematics(dh, q).matrix() - forward_kinematics(urdf, q).matrix()).norm() < 1e-12);
    const Eigen::VectorXd a = inverse_dynamics(dh, q, qd, qdd), b = inverse_dynamics(urdf, q, qd, qdd);
    CHECK((a - b).norm() < 1e-12 * std::max(1.0, a.norm()));
  }
}
