#pragma once

// The forward pass shared by Newton-Euler, its derivatives and the regressor: each body's velocity and spatial
// acceleration at its joint frame's origin in that frame's coordinates, and the wrench algebra of the backward pass
// (Featherstone 2008, ch. 5), on the precomputed chain (rigid_body_model.h). Internal header.

#include <Eigen/Core>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/rigid_body_model.h"

namespace trajan::detail {

struct LinkMotion {
  Eigen::Matrix3d R;         // G_i in G_{i-1}
  Eigen::Vector3d p;
  Eigen::Vector3d s_w, s_v;  // motion subspace: (z, 0) for a revolute joint, (0, z) for a prismatic one
  Eigen::Vector3d w, v;      // angular velocity, velocity of the origin
  Eigen::Vector3d dw, dv;    // spatial acceleration (with the base accelerating at -g: gravity included)
};

// Fills out[0..n-1].
inline void link_motions(const RigidBodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& qdd, const Eigen::Vector3d& gravity, LinkMotion* out) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  // The base accelerates upwards at -g: gravity for every link at no cost (Luh, Walker & Paul's trick).
  Eigen::Vector3d dw = Eigen::Vector3d::Zero(), dv = -gravity;
  for (int i = 0; i < model.num_joints(); ++i) {
    LinkMotion& s = out[i];
    const RigidBody& body = model.bodies[static_cast<std::size_t>(i)];
    const Frame<double> T = body.transform(q[i]);
    s.R = T.R;
    s.p = T.p;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), zero = Eigen::Vector3d::Zero();
    s.s_w = body.prismatic ? zero : z;
    s.s_v = body.prismatic ? z : zero;
    // X: transfer to this body's origin and coordinates.
    const Eigen::Matrix3d Rt = s.R.transpose();
    v = Rt * (v + w.cross(s.p));
    dv = Rt * (dv + dw.cross(s.p));
    w = Rt * w;
    dw = Rt * dw;
    // Then the joint's own motion S qd along z, with A_i = X A_{i-1} + S qdd + V_i x (S qd), spatial (not classical)
    // acceleration; times_z(x, a) = x x (a z).
    const auto times_z = [](const Eigen::Vector3d& x, double a) { return Eigen::Vector3d(a * x.y(), -a * x.x(), 0.0); };
    if (body.prismatic) {
      v.z() += qd[i];
      dv += times_z(w, qd[i]);
      dv.z() += qdd[i];
    } else {
      w.z() += qd[i];
      dw += times_z(w, qd[i]);
      dw.z() += qdd[i];
      dv += times_z(v, qd[i]);
    }
    s.w = w, s.v = v, s.dw = dw, s.dv = dv;
  }
}

// f = I A + V x* (I V) for the body (m, h, I_o), with I [w; v] = [I_o w + h x v; m v - h x w]: the moment about
// the origin n and the force f the body needs.
inline void body_wrench(const InertialParameters& P, const LinkMotion& s, Eigen::Vector3d& n, Eigen::Vector3d& f) {
  const Eigen::Vector3d Iw = P.inertia * s.w + P.first_moment.cross(s.v);
  const Eigen::Vector3d Iv = P.mass * s.v - P.first_moment.cross(s.w);
  n = P.inertia * s.dw + P.first_moment.cross(s.dv) + s.w.cross(Iw) + s.v.cross(Iv);
  f = P.mass * s.dv - P.first_moment.cross(s.dw) + s.w.cross(Iv);
}

// The joint's share of a wrench at its origin: S^T [n; f].
inline double joint_torque(const LinkMotion& s, const Eigen::Vector3d& n, const Eigen::Vector3d& f) {
  return s.s_w.dot(n) + s.s_v.dot(f);
}

// A wrench at body i's origin in its coordinates, moved to body i-1's.
inline void to_parent(const LinkMotion& s, Eigen::Vector3d& n, Eigen::Vector3d& f) {
  f = s.R * f;
  n = s.R * n + s.p.cross(f);
}

}  // namespace trajan::detail
