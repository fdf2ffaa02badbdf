#include "trajan/dynamics/inverse_dynamics.h"

#include <cmath>

#include "trajan/dynamics/chain_storage.h"
#include "trajan/dynamics/link_motion.h"

namespace trajan {

namespace {

// Newton-Euler: the rigid-body torques of the model's bodies under the given gravity.
Eigen::VectorXd newton_euler(const RigidBodyModel& model, const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = model.num_joints();
  detail::ChainStorage<detail::LinkMotion> links(n);
  detail::link_motions(model, q, qd, qdd, gravity, links.data());
  Eigen::VectorXd tau(n);
  Eigen::Vector3d n_child = Eigen::Vector3d::Zero(), f_child = Eigen::Vector3d::Zero();  // from body i+1, in i
  for (int i = n - 1; i >= 0; --i) {
    Eigen::Vector3d moment, force;
    detail::body_wrench(model.bodies[static_cast<std::size_t>(i)].inertia, links[i], moment, force);
    moment += n_child;
    force += f_child;
    tau[i] = detail::joint_torque(links[i], moment, force);
    detail::to_parent(links[i], moment, force);
    n_child = moment, f_child = force;
  }
  return tau;
}

}  // namespace

Eigen::VectorXd rigid_body_torques(const Robot& robot, const std::vector<InertialParameters>& parameters,
                                   const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  return newton_euler(RigidBodyModel(robot, parameters, Eigen::VectorXd::Zero(robot.num_joints())), gravity, q, qd,
                      qdd);
}

double coulomb_shape(const Robot& robot, double qd) { return coulomb_shape(robot.coulomb_smoothing, qd); }

double joint_friction(const Robot& robot, int joint, double qd) {
  const Link& l = robot.links[joint];
  return friction_torque(l.viscous, l.coulomb, robot.coulomb_smoothing, qd);
}

namespace {
FrictionSlope friction_slope(double viscous, double coulomb, double eps, double qd) {
  if (eps == 0.0) return {viscous, 0.0};
  const double r2 = qd * qd + eps * eps, r3 = r2 * std::sqrt(r2);
  return {viscous + coulomb * eps * eps / r3, -3.0 * coulomb * eps * eps * qd / (r3 * r2)};
}
}  // namespace

FrictionSlope joint_friction_slope(const RigidBodyModel& model, int joint, double qd) {
  const RigidBody& b = model.bodies[static_cast<std::size_t>(joint)];
  return friction_slope(b.viscous, b.coulomb, model.coulomb_smoothing, qd);
}

FrictionSlope joint_friction_slope(const Robot& robot, int joint, double qd) {
  const Link& l = robot.links[joint];
  return friction_slope(l.viscous, l.coulomb, robot.coulomb_smoothing, qd);
}

Eigen::VectorXd joint_side_torques(const RigidBodyModel& model, const Eigen::VectorXd& qd) {
  Eigen::VectorXd tau(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    tau[i] = joint_friction(model, i, qd[i]) + model.bodies[static_cast<std::size_t>(i)].torque_offset;
  }
  return tau;
}

Eigen::VectorXd joint_side_torques(const Robot& robot, const Eigen::VectorXd& qd) {
  Eigen::VectorXd tau(robot.num_joints());  // the joints' own terms: no chain to build
  for (int i = 0; i < robot.num_joints(); ++i) tau[i] = joint_friction(robot, i, qd[i]) + robot.links[i].torque_offset;
  return tau;
}

Eigen::VectorXd inverse_dynamics(const RigidBodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd) {
  Eigen::VectorXd tau = newton_euler(model, model.gravity, q, qd, qdd);
  for (int i = 0; i < model.num_joints(); ++i) {
    const RigidBody& b = model.bodies[static_cast<std::size_t>(i)];
    tau[i] += b.armature * qdd[i] + joint_friction(model, i, qd[i]) + b.torque_offset;
  }
  return tau;
}

Eigen::VectorXd inverse_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd) {
  return inverse_dynamics(RigidBodyModel(robot), q, qd, qdd);
}

Eigen::VectorXd gravity_torques(const RigidBodyModel& model, const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.num_joints());
  return newton_euler(model, model.gravity, q, zero, zero);
}

Eigen::VectorXd gravity_torques(const Robot& robot, const Eigen::VectorXd& q) {
  return gravity_torques(RigidBodyModel(robot), q);
}

Eigen::VectorXd coriolis_torques(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.num_joints());
  return newton_euler(RigidBodyModel(robot), Eigen::Vector3d::Zero(), q, qd, zero);
}

}  // namespace trajan
