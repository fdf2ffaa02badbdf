#include "trajan/dynamics/inverse_dynamics.h"

#include <cmath>

#include "trajan/robot/kinematics.h"

namespace trajan {

Eigen::VectorXd rigid_body_torques(const Robot& robot, const std::vector<InertialParameters>& parameters,
                                   const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  const int n = robot.num_joints();
  // Spatial motion vectors as (angular, linear) pairs at each link's origin, in its own coordinates.
  struct State {
    Eigen::Matrix3d R;  // link i in link i-1
    Eigen::Vector3d p;
    Eigen::Vector3d s_w, s_v;  // motion subspace
    Eigen::Vector3d n, f;      // force on link i from link i-1 (moment about the origin, force)
  };
  std::vector<State> links(n);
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
    const InertialParameters& P = parameters[i];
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

namespace {

std::vector<InertialParameters> robot_parameters(const Robot& robot) {
  std::vector<InertialParameters> p;
  for (const Link& l : robot.links) p.push_back(inertial_parameters(l));
  return p;
}

}  // namespace

double coulomb_shape(const Robot& robot, double qd) {
  if (robot.coulomb_smoothing > 0.0) return std::tanh(qd / robot.coulomb_smoothing);
  return static_cast<double>((qd > 0.0) - (qd < 0.0));
}

Eigen::VectorXd friction_torques(const Robot& robot, const Eigen::VectorXd& qd) {
  Eigen::VectorXd tau(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Link& l = robot.links[i];
    tau[i] = l.viscous * qd[i] + l.coulomb * coulomb_shape(robot, qd[i]);
  }
  return tau;
}

Eigen::VectorXd inverse_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd) {
  Eigen::VectorXd tau = rigid_body_torques(robot, robot_parameters(robot), robot.gravity, q, qd, qdd);
  for (int i = 0; i < robot.num_joints(); ++i) tau[i] += robot.links[i].armature * qdd[i];
  return tau + friction_torques(robot, qd);
}

Eigen::VectorXd gravity_torques(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.num_joints());
  return rigid_body_torques(robot, robot_parameters(robot), robot.gravity, q, zero, zero);
}

}  // namespace trajan
