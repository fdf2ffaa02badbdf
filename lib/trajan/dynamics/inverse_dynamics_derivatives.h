#pragma once

// Analytic partial derivatives of inverse dynamics (issue 20, item 5), for the optimiser and for linearised tracking
// analysis: d tau / d q and d tau / d qd of tau = inverse_dynamics(q, qd, qdd), friction included (d tau / d qdd is
// the mass matrix plus the armature: mass_matrix.h). Newton-Euler differentiated pass by pass in every direction
// at once (the tangent recursion of Carpentier & Mansard 2018, "Analytical derivatives of rigid body dynamics
// algorithms", in the joint frames of rigid_body_model.h): with the joint transform's derivative
// d X_i / d q_i = -(S_i x) X_i,
//   dV_i = X_i dV_{i-1} + S_i dqd_i + (V_i x S_i) dq_i
//   dA_i = X_i dA_{i-1} + (X_i A_{i-1}) x S_i dq_i + dV_i x S_i qd_i + V_i x S_i dqd_i
//   dF_i = I_i dA_i + dV_i x* I_i V_i + V_i x* I_i dV_i + sum over children c of X_c^T (dF_c + S_c x* F_c dq_c)
//   d tau_i = S_i^T dF_i (+ the friction's slope on the diagonal of d tau / d qd).

#include <Eigen/Core>

#include "trajan/dynamics/rigid_body_model.h"

namespace trajan {

struct InverseDynamicsDerivatives {
  Eigen::MatrixXd dtau_dq;   // (joints x joints): column j is d tau / d q_j
  Eigen::MatrixXd dtau_dqd;  // (joints x joints)
};

// The model's version is the one for repeated calls; the robot's builds the model first.
InverseDynamicsDerivatives inverse_dynamics_derivatives(const RigidBodyModel& model, const Eigen::VectorXd& q,
                                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);
InverseDynamicsDerivatives inverse_dynamics_derivatives(const Robot& robot, const Eigen::VectorXd& q,
                                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

}  // namespace trajan
