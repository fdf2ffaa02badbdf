#pragma once

#include <Eigen/Core>

#include "trajan/dynamics/rigid_body_model.h"

namespace trajan {

// The Coriolis matrix C(q, qd) of the Christoffel symbols of M, C_ij = sum_k (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i)
// qd_k / 2: the choice for which Mdot - 2C is skew-symmetric (the notes' Proposition 3 proof relies on it).
// Computed recursively in O(n^2) (Echeandia & Wensing 2021): C = sum_i J_i^T (I_i Jdot_i + B_i J_i) over the links,
// with J_i a link's spatial Jacobian, I_i its spatial inertia and B_i(I_i, v_i) = ((v_i x*) I_i - I_i (v_i x) +
// (I_i v_i) xbar*) / 2 its body-level factor, summed over each joint's subtree. The model's version is the one for
// repeated calls; the robot's builds the model first.
Eigen::MatrixXd coriolis_matrix(const RigidBodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
Eigen::MatrixXd coriolis_matrix(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace trajan
