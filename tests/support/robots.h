#pragma once

// The shipped robots, loaded for tests, and random joint states.

#include <random>
#include <string>
#include <vector>

#include "trajan/io/robot_file.h"

namespace trajan::test {

inline Robot load_shipped_robot(const std::string& name) {
  return io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/" + name);
}

inline Eigen::VectorXd random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// The two-link arm with drives: torque limits 25 and 8 N m, viscous 0.5 and Coulomb 0.3 friction on both joints.
inline Robot twolink_with_drives() {
  Robot r = load_shipped_robot("twolink.yaml");
  r.links[0].torque_limit = 25.0;
  r.links[1].torque_limit = 8.0;
  for (Link& l : r.links) l.viscous = 0.5, l.coulomb = 0.3;
  return r;
}

// The robot with friction and armature removed (a conservative rigid-body system).
inline Robot rigid(Robot robot) {
  for (Link& l : robot.links) l.viscous = l.coulomb = l.armature = 0.0;
  return robot;
}

// The robot with armature, friction and offsets on every joint, so that each enters a comparison.
inline Robot with_joint_losses(Robot robot) {
  for (int i = 0; i < robot.num_joints(); ++i) {
    robot.links[i].armature += 0.05 * (i + 1);
    robot.links[i].viscous += 0.3;
    robot.links[i].coulomb += 0.2;
    robot.links[i].torque_offset = 0.1 * (i % 2 ? -1 : 1);
  }
  return robot;
}

// The Coriolis matrix straight from its definition, C_ij = sum_k (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k / 2
// (the Christoffel symbols of M), from dM/dq (mass_matrix_derivatives).
inline Eigen::MatrixXd christoffel_coriolis(const std::vector<Eigen::MatrixXd>& dM, const Eigen::VectorXd& qd) {
  const int n = static_cast<int>(qd.size());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) C(i, j) += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * qd[k];
    }
  }
  return C;
}

}  // namespace trajan::test
