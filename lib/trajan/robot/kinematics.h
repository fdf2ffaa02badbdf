#pragma once

// Forward kinematics and Jacobians of a serial chain. The chain walk is a template on the scalar type so that
// ceres::Jet gives exact derivatives (dJ/dt for the workspace controllers, dM/dq for the Coriolis matrix) from the
// same code that computes the values.

#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <vector>

#include "trajan/robot/robot_model.h"

namespace trajan {

template <typename S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <typename S>
using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

// A rigid transform: maps coordinates in the child frame to the parent, x_parent = R x_child + p.
template <typename S>
struct Frame {
  Mat3<S> R = Mat3<S>::Identity();
  Vec3<S> p = Vec3<S>::Zero();
  Frame operator*(const Frame& b) const { return {R * b.R, R * b.p + p}; }
};

// Link i's frame in link i-1's frame at joint coordinate q (before * motion(q + offset) * after).
template <typename S>
Frame<S> link_transform(const Link& link, const S& q) {
  using std::cos;
  using std::sin;
  const S x = q + S(link.offset);
  const Frame<S> before{link.before.linear().cast<S>(), link.before.translation().cast<S>()};
  const Frame<S> after{link.after.linear().cast<S>(), link.after.translation().cast<S>()};
  if (link.type == JointType::kRevolute && link.axis == Eigen::Vector3d::UnitZ()) {
    // The common case (every DH joint, most URDF ones): Rz(x) applied to rows, then the fixed parts only where they
    // are not the identity (standard DH has no `before` rotation, modified DH and URDF no `after` rotation).
    S c, s;
    if constexpr (std::is_same_v<S, double>) {
      ::sincos(x, &s, &c);  // one call for both: the trig is most of the cost of a Newton-Euler pass
    } else {
      c = cos(x), s = sin(x);
    }
    Frame<S> m;  // Rz(x) * after
    m.R.row(0) = c * after.R.row(0) - s * after.R.row(1);
    m.R.row(1) = s * after.R.row(0) + c * after.R.row(1);
    m.R.row(2) = after.R.row(2);
    m.p << c * after.p.x() - s * after.p.y(), s * after.p.x() + c * after.p.y(), after.p.z();
    if (link.before.linear().isIdentity(0.0)) {
      m.p += before.p;
      return m;
    }
    return before * m;
  }
  Frame<S> motion;
  const Vec3<S> a = link.axis.cast<S>();
  if (link.type == JointType::kRevolute) {
    // Rodrigues for the unit axis a: R = cos(x) I + sin(x) a^ + (1 - cos(x)) a a^T.
    Mat3<S> h;
    h << S(0), -a.z(), a.y(), a.z(), S(0), -a.x(), -a.y(), a.x(), S(0);
    motion.R = cos(x) * Mat3<S>::Identity() + sin(x) * h + (S(1) - cos(x)) * (a * a.transpose());
  } else {
    motion.p = a * x;
  }
  return before * motion * after;
}

// Every link frame in the base frame; element i is link i + 1 (the last is the flange, before the tool).
template <typename S>
std::vector<Frame<S>> link_frames(const Robot& robot, const VecX<S>& q) {
  std::vector<Frame<S>> frames;
  Frame<S> f;
  for (int i = 0; i < robot.num_joints(); ++i) {
    f = f * link_transform(robot.links[i], q[i]);
    frames.push_back(f);
  }
  return frames;
}

// The tool frame in the base frame.
template <typename S>
Frame<S> tool_frame(const Robot& robot, const VecX<S>& q) {
  const Frame<S> tool{robot.tool.linear().cast<S>(), robot.tool.translation().cast<S>()};
  return link_frames(robot, q).back() * tool;
}

// The joint axis of link i in its own link frame, as the motion subspace: angular part s_w and linear part s_v of
// the link-origin velocity per unit joint rate (revolute: s_w = axis, s_v = o x axis with o the joint origin;
// prismatic: s_w = 0, s_v = axis).
struct MotionSubspace {
  Eigen::Vector3d angular, linear;
};
MotionSubspace motion_subspace(const Link& link);

// Geometric Jacobian of the tool frame origin in base coordinates: rows 0-2 its linear velocity, rows 3-5 the
// angular velocity.
Eigen::MatrixXd geometric_jacobian(const Robot& robot, const Eigen::VectorXd& q);
// Murray, Li & Sastry's spatial Jacobian (twist [v_s; w_s], v_s = pdot - w x p) and body Jacobian
// (twist [R^T pdot; R^T w]) of the tool frame.
Eigen::MatrixXd spatial_jacobian(const Robot& robot, const Eigen::VectorXd& q);
Eigen::MatrixXd body_jacobian(const Robot& robot, const Eigen::VectorXd& q);
// d/dt of the geometric Jacobian along qd (exact, by forward-mode differentiation).
Eigen::MatrixXd geometric_jacobian_derivative(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

Eigen::Isometry3d forward_kinematics(const Robot& robot, const Eigen::VectorXd& q);

}  // namespace trajan
