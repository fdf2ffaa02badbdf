// Analytic partial derivatives of inverse dynamics (issue 20, item 5) against central differences.

#include "trajan/dynamics/inverse_dynamics_derivatives.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/robots.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"

using namespace trajan;
using namespace trajan::test;

namespace {

// d tau / d x_j by central differences of step h (truncation h^2, rounding eps |tau| / h: about 1e-9 relative).
template <typename Shift>
Eigen::MatrixXd central_differences(int n, const Shift& torques_at) {
  const double h = 1e-5;
  Eigen::MatrixXd d(n, n);
  for (int j = 0; j < n; ++j) d.col(j) = (torques_at(j, h) - torques_at(j, -h)) / (2.0 * h);
  return d;
}

}  // namespace

TEST_CASE("inverse dynamics derivatives d tau / d q and d tau / d qd equal central differences (PUMA 560 as DH and "
          "URDF, two-link, Panda URDF, with friction and armature; 300 random states each)",
          "[dynamics][random]") {
  for (const char* name : {"puma560.yaml", "puma560.urdf", "twolink.yaml", "panda.urdf"}) {
    Robot r = with_joint_losses(load_shipped_robot(name));
    // Smoothed Coulomb friction as wide as 0.05 rad/s: the PUMA's own 1e-3 rad/s curves so sharply near rest that
    // central differences of step 1e-5 miss its slope there (its own slope is joint_friction_slope, tested apart).
    r.coulomb_smoothing = std::max(r.coulomb_smoothing, 0.05);
    const int n = r.num_joints();
    std::mt19937 rng(2027);
    for (int trial = 0; trial < 300; ++trial) {
      const Eigen::VectorXd q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 3.0),
                            qdd = random_vector(rng, n, 10.0);
      INFO(name << " trial " << trial << ": q = " << q.transpose() << ", qd = " << qd.transpose()
                << ", qdd = " << qdd.transpose());
      const InverseDynamicsDerivatives d = inverse_dynamics_derivatives(r, q, qd, qdd);
      const Eigen::MatrixXd by_q = central_differences(n, [&](int j, double h) {
        Eigen::VectorXd shifted = q;
        shifted[j] += h;
        return inverse_dynamics(r, shifted, qd, qdd);
      });
      const Eigen::MatrixXd by_qd = central_differences(n, [&](int j, double h) {
        Eigen::VectorXd shifted = qd;
        shifted[j] += h;
        return inverse_dynamics(r, q, shifted, qdd);
      });
      INFO("d tau / d q\n" << d.dtau_dq << "\ncentral differences\n" << by_q << "\nd tau / d qd\n" << d.dtau_dqd
                           << "\ncentral differences\n" << by_qd);
      CHECK((d.dtau_dq - by_q).norm() <= 1e-6 * std::max(1.0, by_q.norm()));
      CHECK((d.dtau_dqd - by_qd).norm() <= 1e-6 * std::max(1.0, by_qd.norm()));
    }
  }
}

TEST_CASE("the friction's slopes in qd equal central differences, near rest too (PUMA 560's smoothing)",
          "[dynamics]") {
  Robot r = load_shipped_robot("puma560.yaml");
  REQUIRE(r.coulomb_smoothing > 0.0);
  std::mt19937 rng(77);
  for (int trial = 0; trial < 400; ++trial) {
    const int joint = trial % r.num_joints();
    r.links[joint].viscous = 0.3;
    r.links[joint].coulomb = 2.0;
    const double scale = trial % 2 ? 3.0 : 5.0 * r.coulomb_smoothing;  // at speed, and within the smoothing
    const double qd = std::uniform_real_distribution<double>(-scale, scale)(rng);
    const double h = 1e-4 * std::max(r.coulomb_smoothing, std::abs(qd));
    INFO("joint " << joint + 1 << ", qd = " << qd);
    const FrictionSlope slope = joint_friction_slope(r, joint, qd);
    const double first = (joint_friction(r, joint, qd + h) - joint_friction(r, joint, qd - h)) / (2.0 * h);
    const double second = (joint_friction_slope(r, joint, qd + h).first - joint_friction_slope(r, joint, qd - h).first) /
                          (2.0 * h);
    CHECK(slope.first == Approx(first).epsilon(1e-6));
    CHECK(slope.second == Approx(second).epsilon(1e-6).margin(1e-6 * std::abs(first) / r.coulomb_smoothing));
  }
}

TEST_CASE("inverse dynamics derivatives against the exact dM/dq of forward-mode differentiation (ceres::Jet): "
          "d tau / d q = dM/dq qdd at rest, d tau / d qd = 2 C without acceleration (gravity and friction off; PUMA "
          "560, two-link, Panda URDF; 100 random states each)",
          "[dynamics][random]") {
  for (const char* name : {"puma560.yaml", "twolink.yaml", "panda.urdf"}) {
    Robot r = rigid(load_shipped_robot(name));
    r.gravity.setZero();
    const int n = r.num_joints();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    std::mt19937 rng(2028);
    for (int trial = 0; trial < 100; ++trial) {
      const Eigen::VectorXd q = random_vector(rng, n, 3.0), qd = random_vector(rng, n, 2.0),
                            qdd = random_vector(rng, n, 5.0);
      INFO(name << " trial " << trial << ": q = " << q.transpose() << ", qd = " << qd.transpose()
                << ", qdd = " << qdd.transpose());
      const std::vector<Eigen::MatrixXd> dM = mass_matrix_derivatives(r, q);
      Eigen::MatrixXd dM_qdd(n, n);
      for (int j = 0; j < n; ++j) dM_qdd.col(j) = dM[j] * qdd;
      const Eigen::MatrixXd christoffel = christoffel_coriolis(dM, qd);
      const Eigen::MatrixXd by_q = inverse_dynamics_derivatives(r, q, zero, qdd).dtau_dq;
      const Eigen::MatrixXd by_qd = inverse_dynamics_derivatives(r, q, qd, zero).dtau_dqd;
      CHECK((by_q - dM_qdd).norm() <= 1e-10 * std::max(1.0, dM_qdd.norm()));
      CHECK((by_qd - 2.0 * christoffel).norm() <= 1e-10 * std::max(1.0, christoffel.norm()));
    }
  }
}
