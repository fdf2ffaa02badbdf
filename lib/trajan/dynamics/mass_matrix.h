#pragma once

#include <Eigen/Core>

#include <vector>

#include "trajan/dynamics/rigid_body_model.h"

namespace trajan {

// M(q), symmetric positive definite, including the armature on the diagonal (composite rigid body algorithm). The
// model's version is the one for repeated calls; the robot's builds the model first.
Eigen::MatrixXd mass_matrix(const RigidBodyModel& model, const Eigen::VectorXd& q);
Eigen::MatrixXd mass_matrix(const Robot& robot, const Eigen::VectorXd& q);

// M(q) with the dynamic parameters pi of parameter_vector (13 per link) in place of the robot's own.
Eigen::MatrixXd mass_matrix(const Robot& robot, const Eigen::VectorXd& pi, const Eigen::VectorXd& q);

// dM/dq_k for k = 0..n-1, exact (forward-mode differentiation of the same algorithm).
std::vector<Eigen::MatrixXd> mass_matrix_derivatives(const Robot& robot, const Eigen::VectorXd& q);

}  // namespace trajan
