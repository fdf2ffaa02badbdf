#pragma once

// The forward pass shared by Newton-Euler and the regressor: each link's velocity and spatial acceleration at its
// origin in its own coordinates, and the wrench algebra of the backward pass (Featherstone 2008, ch. 5).
// Internal header.

#include <Eigen/Core>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/robot/kinematics.h"

namespace trajan::detail {

struct LinkMotion {
  Eigen::Matrix3d R;         // link i in link i-1
  Eigen::Vector3d p;
  Eigen::Vector3d s_w, s_v;  // motion subspace
  Eigen::Vector3d w, v;      // angular velocity, velocity of the origin
  Eigen::Vector3d dw, dv;    // spatial acceleration (with the base accelerating at -g: gravity included)
};

// Fills out[0..n-1].
inline void link_motions(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity, LinkMotion* out) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  // The base accelerates upwards at -g: gravity for every link at no cost (Luh, Walker & Paul's trick).
  Eigen::Vector3d dw = Eigen::Vector3d::Zero(), dv = -gravity;
  for (int i = 0; i < robot.num_joints(); ++i) {
    LinkMotion& s = out[i];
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
    s.w = w, s.v = v, s.dw = dw, s.dv = dv;
  }
}

// f = I A + V x* (I V) for the body (m, h, I_o), with I [w; v] = [I_o w + h x v; m v - h x w]: the moment about
// the origin n and the force f the link needs.
inline void body_wrench(const InertialParameters& P, const LinkMotion& s, Eigen::Vector3d& n, Eigen::Vector3d& f) {
  const Eigen::Vector3d Iw = P.inertia * s.w + P.first_moment.cross(s.v);
  const Eigen::Vector3d Iv = P.mass * s.v - P.first_moment.cross(s.w);
  n = P.inertia * s.dw + P.first_moment.cross(s.dv) + s.w.cross(Iw) + s.v.cross(Iv);
  f = P.mass * s.dv - P.first_moment.cross(s.dw) + s.w.cross(Iv);
}

// A wrench at link i's origin in link i's coordinates, moved to link i-1's.
inline void to_parent(const LinkMotion& s, Eigen::Vector3d& n, Eigen::Vector3d& f) {
  f = s.R * f;
  n = s.R * n + s.p.cross(f);
}

}  // namespace trajan::detail
