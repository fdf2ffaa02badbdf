#pragma once

#include <Eigen/Core>

#include "trajan/dynamics/rigid_body_model.h"

namespace trajan {

// qdd = M^-1 (tau - C qd - N - friction - offset), by the articulated-body algorithm (Featherstone 2008, ch. 7:
// three passes over the chain, O(n), no mass matrix formed). The armature enters each joint's articulated inertia
// D_i = S_i^T I^A_i S_i + J_m,i, as inverse_dynamics adds J_m,i qdd_i. The model's version is the one for repeated
// calls (it takes views, so that parts of a state vector are not copied); the robot's builds the model first.
Eigen::VectorXd forward_dynamics(const RigidBodyModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& tau);
Eigen::VectorXd forward_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& tau);

}  // namespace trajan
