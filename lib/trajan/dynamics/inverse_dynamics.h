#pragma once

// Rigid-body dynamics of the chain, M(q) qdd + C(q, qd) qd + N(q) (+ friction) = tau (the notes' manipulator
// equation), by the recursive Newton-Euler algorithm (Luh, Walker & Paul 1980; spatial form of Featherstone 2008,
// ch. 5) in link coordinates.

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/rigid_body_model.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

// tau = M qdd + C qd + N + viscous qd + coulomb coulomb_shape(qd) + armature qdd + torque_offset. The model's
// version is the one for repeated calls; the robot's builds the model first.
Eigen::VectorXd inverse_dynamics(const RigidBodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd);
Eigen::VectorXd inverse_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd);

// The rigid-body part only (no friction, no armature), with the given inertial parameters and gravity: the
// dynamics is linear in the parameters, which the regressor uses.
Eigen::VectorXd rigid_body_torques(const Robot& robot, const std::vector<InertialParameters>& parameters,
                                   const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd);

// Gravity torques N(q).
Eigen::VectorXd gravity_torques(const RigidBodyModel& model, const Eigen::VectorXd& q);
Eigen::VectorXd gravity_torques(const Robot& robot, const Eigen::VectorXd& q);
// C(q, qd) qd by Newton-Euler (no gravity, no acceleration), where the matrix (coriolis_matrix.h) is not needed.
Eigen::VectorXd coriolis_torques(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

// What each joint adds to the rigid body's torque at velocity qd: friction, viscous qd + coulomb coulomb_shape(qd),
// and the constant torque offset.
Eigen::VectorXd joint_side_torques(const RigidBodyModel& model, const Eigen::VectorXd& qd);
Eigen::VectorXd joint_side_torques(const Robot& robot, const Eigen::VectorXd& qd);
// qd / sqrt(qd^2 + eps^2) with eps = the Coulomb smoothing, or sign(qd) when eps is 0 (sign(0) = 0): an algebraic
// sigmoid as smooth as tanh(qd / eps), with the same slope at rest, and several times cheaper; inline, as the
// friction below, for it runs in every right-hand side of a simulation.
inline double coulomb_shape(double smoothing, double qd) {
  if (smoothing > 0.0) return qd / std::sqrt(qd * qd + smoothing * smoothing);
  return static_cast<double>((qd > 0.0) - (qd < 0.0));
}
double coulomb_shape(const Robot& robot, double qd);
// Friction torque of one joint: viscous qd + coulomb coulomb_shape(qd).
inline double friction_torque(double viscous, double coulomb, double smoothing, double qd) {
  return viscous * qd + coulomb * coulomb_shape(smoothing, qd);
}
inline double joint_friction(const RigidBodyModel& model, int joint, double qd) {
  const RigidBody& b = model.bodies[static_cast<std::size_t>(joint)];
  return friction_torque(b.viscous, b.coulomb, model.coulomb_smoothing, qd);
}
double joint_friction(const Robot& robot, int joint, double qd);
// Its first and second derivatives in qd: viscous + coulomb eps^2 / r^3 and -3 coulomb eps^2 qd / r^5 with
// r = sqrt(qd^2 + eps^2) (viscous and 0 where eps = 0, away from rest).
struct FrictionSlope {
  double first = 0.0, second = 0.0;
};
FrictionSlope joint_friction_slope(const RigidBodyModel& model, int joint, double qd);
FrictionSlope joint_friction_slope(const Robot& robot, int joint, double qd);

}  // namespace trajan
