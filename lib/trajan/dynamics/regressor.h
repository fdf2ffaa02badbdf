#pragma once

#include <Eigen/Core>

#include "trajan/robot/robot_model.h"

namespace trajan {

// Y(q, qd, qdd) with inverse_dynamics = Y pi, pi = parameter_vector(robot) (13 columns per link: the 10 inertial
// parameters about the link origin, viscous, coulomb, armature; the notes' Property 2). The rigid-body columns are
// the Newton-Euler torques of a unit parameter, exact because the algorithm is linear in (m, h, I_o).
Eigen::MatrixXd regressor(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd);

// The robot with its parameters replaced by pi (the inverse of parameter_vector; COM and inertia about it are
// recovered from (m, h, I_o), so m must be positive where h is nonzero).
Robot with_parameters(const Robot& robot, const Eigen::VectorXd& pi);

}  // namespace trajan
