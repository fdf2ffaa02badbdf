#pragma once

// The chain as the dynamics algorithms use it, precomputed once per robot (as Pinocchio's Model or RBDL's Model):
// what does not depend on q is computed here, not in every call. Each body is described in its joint frame
// G_i = F_{i-1} before_i Q_i motion_z(q_i + offset_i), where Q_i turns z onto the joint axis, so that every joint
// (DH or URDF, any axis) moves by Rz(x) or Tz(x) and its motion subspace is a unit vector (Featherstone 2008, §4.4:
// a joint's transform is X_J(q) X_T with X_T fixed). The link frame is F_i = G_i link_in_joint_i.

#include <Eigen/Core>
#include <vector>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/robot/kinematics.h"

namespace trajan {

// Each body starts a cache line: with its 3 x 3 blocks straddling lines, as the heap happened to place them, the
// articulated-body algorithm ran 10 % slower (880 against 795 ns on the PUMA 560, same code).
struct alignas(64) RigidBody {
  Frame<double> fixed;           // G_i before its motion, in G_{i-1}: link_in_joint_{i-1} before_i Q_i
  Frame<double> link_in_joint;   // F_i in G_i: Q_i^T after_i
  bool prismatic = false;
  double offset = 0.0;           // joint coordinate = q + offset
  InertialParameters inertia;    // about G_i's origin, in G_i's axes
  // The same about the centre of mass (for a positive mass): its position in G_i and the inertia about it.
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_about_centre = Eigen::Matrix3d::Zero();
  double armature = 0.0, viscous = 0.0, coulomb = 0.0, torque_offset = 0.0;

  // G_i in G_{i-1} at joint coordinate q.
  template <typename S>
  Frame<S> transform(const S& q) const;
};

struct RigidBodyModel {
  // The robot's own inertial parameters, or the given ones (link frames, about the link origins) with the given
  // armatures.
  explicit RigidBodyModel(const Robot& robot);
  RigidBodyModel(const Robot& robot, const std::vector<InertialParameters>& link_parameters,
                 const Eigen::VectorXd& armature);

  std::vector<RigidBody> bodies;
  Eigen::Vector3d gravity;
  double coulomb_smoothing;

  int num_joints() const { return static_cast<int>(bodies.size()); }
};

// (m, h, I_o) of a body about its frame's origin, expressed about the origin of the frame (R, p) it sits in:
// h' = R h + m p, I' = R I R^T - (p^ (R h)^ + (R h)^ p^) - m p^ p^ (the parallel-axis theorem in first-moment form),
// with a^ b^ = b a^T - (a . b) 1 written out.
template <typename S>
void shift_inertia(const Mat3<S>& R, const Vec3<S>& p, S& mass, Vec3<S>& first_moment, Mat3<S>& inertia) {
  const Vec3<S> Rh = R * first_moment;
  const Mat3<S> cross_terms = p * Rh.transpose() + Rh * p.transpose() + mass * (p * p.transpose());
  inertia = R * inertia * R.transpose() - cross_terms;
  inertia.diagonal().array() += S(2) * p.dot(Rh) + mass * p.squaredNorm();
  first_moment = Rh + mass * p;
}

template <typename S>
Frame<S> RigidBody::transform(const S& q) const {
  const S x = q + S(offset);
  Frame<S> T{fixed.R.cast<S>(), fixed.p.cast<S>()};
  if (prismatic) {
    T.p += T.R.col(2) * x;
    return T;
  }
  S c, s;
  if constexpr (std::is_same_v<S, double>) {
    ::sincos(x, &s, &c);  // one call for both: the trig is a large part of a Newton-Euler pass
  } else {
    using std::cos;
    using std::sin;
    c = cos(x), s = sin(x);
  }
  // fixed.R * Rz(x): only the first two columns turn.
  const Vec3<S> x_axis = T.R.col(0), y_axis = T.R.col(1);
  T.R.col(0) = c * x_axis + s * y_axis;
  T.R.col(1) = c * y_axis - s * x_axis;
  return T;
}

}  // namespace trajan
