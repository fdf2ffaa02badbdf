#include "trajan/dynamics/inverse_dynamics.h"

#include <array>
#include <cmath>

#include "trajan/dynamics/link_motion.h"

namespace trajan {

namespace {

// Fixed storage for the usual chain lengths: Newton-Euler runs in every right-hand side of a simulation.
constexpr int kInline = 12;

// Newton-Euler with the inertial parameters of link i given by parameter(i): the robot's own, or another set.
template <typename Parameters>
Eigen::VectorXd newton_euler(const Robot& robot, const Parameters& parameter, const Eigen::Vector3d& gravity,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = robot.num_joints();
  std::array<detail::LinkMotion, kInline> inline_links;
  std::vector<detail::LinkMotion> heap_links(n > kInline ? n : 0);
  detail::LinkMotion* links = n > kInline ? heap_links.data() : inline_links.data();
  detail::link_motions(robot, q, qd, qdd, gravity, links);
  Eigen::VectorXd tau(n);
  Eigen::Vector3d n_child = Eigen::Vector3d::Zero(), f_child = Eigen::Vector3d::Zero();  // from link i+1, in i
  for (int i = n - 1; i >= 0; --i) {
    Eigen::Vector3d moment, force;
    detail::body_wrench(parameter(i), links[i], moment, force);
    moment += n_child;
    force += f_child;
    tau[i] = links[i].s_w.dot(moment) + links[i].s_v.dot(force);
    detail::to_parent(links[i], moment, force);
    n_child = moment, f_child = force;
  }
  return tau;
}

}  // namespace

Eigen::VectorXd rigid_body_torques(const Robot& robot, const std::vector<InertialParameters>& parameters,
                                   const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  return newton_euler(robot, [&](int i) -> const InertialParameters& { return parameters[i]; }, gravity, q, qd, qdd);
}

double coulomb_shape(const Robot& robot, double qd) {
  // The algebraic sigmoid qd / sqrt(qd^2 + eps^2): as smooth as tanh(qd / eps), with the same slope at rest, and
  // several times cheaper (it runs in every right-hand side of a simulation).
  const double eps = robot.coulomb_smoothing;
  if (eps > 0.0) return qd / std::sqrt(qd * qd + eps * eps);
  return static_cast<double>((qd > 0.0) - (qd < 0.0));
}

double joint_friction(const Robot& robot, int joint, double qd) {
  const Link& l = robot.links[joint];
  return l.viscous * qd + l.coulomb * coulomb_shape(robot, qd);
}

FrictionSlope joint_friction_slope(const Robot& robot, int joint, double qd) {
  const Link& l = robot.links[joint];
  const double eps = robot.coulomb_smoothing;
  if (eps == 0.0) return {l.viscous, 0.0};
  const double r2 = qd * qd + eps * eps, r3 = r2 * std::sqrt(r2);
  return {l.viscous + l.coulomb * eps * eps / r3, -3.0 * l.coulomb * eps * eps * qd / (r3 * r2)};
}

Eigen::VectorXd joint_side_torques(const Robot& robot, const Eigen::VectorXd& qd) {
  Eigen::VectorXd tau(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) tau[i] = joint_friction(robot, i, qd[i]) + robot.links[i].torque_offset;
  return tau;
}

Eigen::VectorXd inverse_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd) {
  const auto own = [&](int i) { return inertial_parameters(robot.links[i]); };
  Eigen::VectorXd tau = newton_euler(robot, own, robot.gravity, q, qd, qdd);
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Link& l = robot.links[i];
    tau[i] += l.armature * qdd[i] + joint_friction(robot, i, qd[i]) + l.torque_offset;
  }
  return tau;
}

Eigen::VectorXd gravity_torques(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.num_joints());
  return newton_euler(robot, [&](int i) { return inertial_parameters(robot.links[i]); }, robot.gravity, q, zero, zero);
}

Eigen::VectorXd coriolis_torques(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.num_joints());
  return newton_euler(robot, [&](int i) { return inertial_parameters(robot.links[i]); }, Eigen::Vector3d::Zero(), q,
                      qd, zero);
}

}  // namespace trajan
