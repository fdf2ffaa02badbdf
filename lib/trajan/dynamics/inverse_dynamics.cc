#include "trajan/dynamics/inverse_dynamics.h"

#include <array>
#include <cmath>

#include "trajan/robot/kinematics.h"

namespace trajan {

namespace {

// Newton-Euler with the inertial parameters of link i given by parameter(i): the robot's own, or the regressor's
// unit parameters.
template <typename Parameters>
Eigen::VectorXd newton_euler(const Robot& robot, const Parameters& parameter, const Eigen::Vector3d& gravity,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = robot.num_joints();
  // Spatial motion vectors as (angular, linear) pairs at each link's origin, in its own coordinates.
  struct State {
    Eigen::Matrix3d R;  // link i in link i-1
    Eigen::Vector3d p;
    Eigen::Vector3d s_w, s_v;  // motion subspace
    Eigen::Vector3d n, f;      // force on link i from link i-1 (moment about the origin, force)
  };
  // Fixed storage for the usual chain lengths: this runs in every right-hand side of a simulation.
  constexpr int kInline = 12;
  std::array<State, kInline> inline_links;
  std::vector<State> heap_links(n > kInline ? n : 0);
  State* links = n > kInline ? heap_links.data() : inline_links.data();
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  // The base accelerates upwards at -g: gravity for every link at no cost (Luh, Walker & Paul's trick).
  Eigen::Vector3d dw = Eigen::Vector3d::Zero(), dv = -gravity;
  for (int i = 0; i < n; ++i) {
    State& s = links[i];
    const Frame<double> T = link_transform(robot.links[i], q[i]);
    s.R = T.R;
    s.p = T.p;
    const MotionSubspace S = motion_subspace(robot.links[i]);
    s.s_w = S.angular;
    s.s_v = S.linear;
    const Eigen::Matrix3d Rt = s.R.transpose();
    // X: transfer to this link's origin and coordinates; then add the joint's own motion.
    const Eigen::Vector3d w_in = Rt * w, v_in = Rt * (v + w.cross(s.p));
    const Eigen::Vector3d dw_in = Rt * dw, dv_in = Rt * (dv + dw.cross(s.p));
    const Eigen::Vector3d jw = s.s_w * qd[i], jv = s.s_v * qd[i];
    w = w_in + jw;
    v = v_in + jv;
    // A_i = X A_{i-1} + S qdd + V_i x (S qd), spatial (not classical) acceleration.
    dw = dw_in + s.s_w * qdd[i] + w.cross(jw);
    dv = dv_in + s.s_v * qdd[i] + w.cross(jv) + v.cross(jw);
    // f = I A + V x* (I V), with I from (m, h, I_o): I [w; v] = [I_o w + h x v; m v - h x w].
    const InertialParameters P = parameter(i);
    const Eigen::Vector3d Iw = P.inertia * w + P.first_moment.cross(v);
    const Eigen::Vector3d Iv = P.mass * v - P.first_moment.cross(w);
    s.n = P.inertia * dw + P.first_moment.cross(dv) + w.cross(Iw) + v.cross(Iv);
    s.f = P.mass * dv - P.first_moment.cross(dw) + w.cross(Iv);
  }
  Eigen::VectorXd tau(n);
  for (int i = n - 1; i >= 0; --i) {
    State& s = links[i];
    tau[i] = s.s_w.dot(s.n) + s.s_v.dot(s.f);
    if (i > 0) {
      const Eigen::Vector3d f = s.R * s.f;
      links[i - 1].n += s.R * s.n + s.p.cross(f);
      links[i - 1].f += f;
    }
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

Eigen::VectorXd friction_torques(const Robot& robot, const Eigen::VectorXd& qd) {
  Eigen::VectorXd tau(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) tau[i] = joint_friction(robot, i, qd[i]);
  return tau;
}

Eigen::VectorXd inverse_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd) {
  const auto own = [&](int i) { return inertial_parameters(robot.links[i]); };
  Eigen::VectorXd tau = newton_euler(robot, own, robot.gravity, q, qd, qdd);
  for (int i = 0; i < robot.num_joints(); ++i) tau[i] += robot.links[i].armature * qdd[i] + joint_friction(robot, i, qd[i]);
  return tau;
}

Eigen::VectorXd gravity_torques(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.num_joints());
  return newton_euler(robot, [&](int i) { return inertial_parameters(robot.links[i]); }, robot.gravity, q, zero, zero);
}

}  // namespace trajan
