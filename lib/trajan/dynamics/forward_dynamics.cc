#include "trajan/dynamics/forward_dynamics.h"

#include "trajan/dynamics/chain_storage.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/lie/so3.h"

namespace trajan {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Spatial vectors are [angular; linear] about the base origin in base coordinates (Featherstone 2008, §2.9 and the
// base-coordinate form of §7.3): the bodies then share one frame, so no articulated inertia is moved from a body to
// its parent, the costliest step of the body-coordinate algorithm; each body's own inertia is moved once, to the base.
// v x m u and v x* f (Featherstone (2.31), (2.32)).
Vector6 cross_motion(const Vector6& v, const Vector6& u) {
  Vector6 r;
  r << v.head<3>().cross(u.head<3>()), v.head<3>().cross(u.tail<3>()) + v.tail<3>().cross(u.head<3>());
  return r;
}
Vector6 cross_force(const Vector6& v, const Vector6& f) {
  Vector6 r;
  r << v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>()), v.head<3>().cross(f.tail<3>());
  return r;
}

// A spatial inertia [A B; B^T C] (A and C symmetric) about the base origin in base axes, held as its 3 x 3 blocks:
// the 6 x 6 products of the algorithm reduce to 3 x 3 ones (Featherstone 2008, §2.13).
struct BlockInertia {
  Eigen::Matrix3d A, B, C;

  Vector6 operator*(const Vector6& m) const {
    Vector6 r;
    r << A * m.head<3>() + B * m.tail<3>(), B.transpose() * m.head<3>() + C * m.tail<3>();
    return r;
  }
  BlockInertia& operator+=(const BlockInertia& o) {
    A += o.A, B += o.B, C += o.C;
    return *this;
  }
  // I - U U^T / D, given 1 / D.
  BlockInertia minus_outer(const Vector6& U, double inverse_D) const {
    const Eigen::Vector3d n = U.head<3>() * inverse_D, f = U.tail<3>() * inverse_D;
    return {A - n * U.head<3>().transpose(), B - n * U.tail<3>().transpose(), C - f * U.tail<3>().transpose()};
  }
};

// A body's (m, h, I_o) about its joint frame's origin in that frame's axes, the frame at (R, p), moved to the base
// origin and axes: where it has a centre of mass c' = p + R c, as I_O = R I_c R^T + m (|c'|^2 1 - c' c'^T) written
// out (shift_inertia with no first moment to carry, but 7 % of the whole algorithm slower through it), else by
// shift_inertia.
InertialParameters in_base(const RigidBody& body, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  InertialParameters b;
  if (body.inertia.mass > 0.0) {
    const Eigen::Vector3d c = p + R * body.centre_of_mass;
    b.mass = body.inertia.mass;
    b.first_moment = b.mass * c;
    b.inertia = R * body.inertia_about_centre * R.transpose() - b.first_moment * c.transpose();
    b.inertia.diagonal().array() += b.first_moment.dot(c);
    return b;
  }
  b = body.inertia;
  shift_inertia(R, p, b.mass, b.first_moment, b.inertia);
  return b;
}

// Its spatial inertia I [w; u] = [I_O w + h x u; m u - h x w] as blocks, and I v without them (a third of the work).
BlockInertia spatial_inertia(const InertialParameters& b) {
  return {b.inertia, so3::hat(b.first_moment), b.mass * Eigen::Matrix3d::Identity()};
}
Vector6 momentum(const InertialParameters& b, const Vector6& v) {
  const Eigen::Vector3d w = v.head<3>(), u = v.tail<3>();
  Vector6 r;
  r << b.inertia * w + b.first_moment.cross(u), b.mass * u - b.first_moment.cross(w);
  return r;
}

struct ArticulatedBody {
  Vector6 S;        // motion subspace: revolute [z; p x z], prismatic [0; z] (z the joint axis, p its frame origin)
  Vector6 c;        // velocity-product acceleration v x m (S qd)
  BlockInertia IA;  // articulated inertia
  Vector6 pA;       // articulated bias force
  Vector6 U;        // IA S
  double inverse_D = 0, u = 0;  // 1 / (S^T U + armature)
};

}  // namespace

Eigen::VectorXd forward_dynamics(const RigidBodyModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& tau) {
  const int n = model.num_joints();
  detail::ChainStorage<ArticulatedBody> L(n);
  // Pass 1, outwards: the joint frames, velocities, velocity products, the bodies' own inertias and bias forces
  // (7.1)-(7.3).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Vector6 v = Vector6::Zero();
  for (int i = 0; i < n; ++i) {
    ArticulatedBody& a = L[i];
    const RigidBody& body = model.bodies[static_cast<std::size_t>(i)];
    const Frame<double> T = body.transform(q[i]);
    if (i == 0) {  // the base frame is the identity
      R = T.R, p = T.p;
    } else {
      p += R * T.p;
      R = R * T.R;
    }
    const Eigen::Vector3d z = R.col(2);
    if (body.prismatic) {
      a.S << Eigen::Vector3d::Zero(), z;
    } else {
      a.S << z, p.cross(z);
    }
    const Vector6 joint = a.S * qd[i];
    v += joint;
    a.c = cross_motion(v, joint);
    const InertialParameters own = in_base(body, R, p);
    a.IA = spatial_inertia(own);
    a.pA = cross_force(v, momentum(own, v));
  }
  // Pass 2, inwards: articulated inertias and bias forces, each added to the parent's (7.4)-(7.7).
  for (int i = n - 1; i >= 0; --i) {
    ArticulatedBody& a = L[i];
    const RigidBody& body = model.bodies[static_cast<std::size_t>(i)];
    a.U = a.IA * a.S;
    a.inverse_D = 1.0 / (a.S.dot(a.U) + body.armature);
    a.u = tau[i] - joint_friction(model, i, qd[i]) - body.torque_offset - a.S.dot(a.pA);
    if (i > 0) {
      const BlockInertia Ia = a.IA.minus_outer(a.U, a.inverse_D);
      L[i - 1].IA += Ia;
      L[i - 1].pA += a.pA + Ia * a.c + a.U * (a.u * a.inverse_D);
    }
  }
  // Pass 3, outwards: accelerations, the base accelerating upwards at -g (gravity for every body at no cost).
  Vector6 acceleration;
  acceleration << Eigen::Vector3d::Zero(), -model.gravity;
  Eigen::VectorXd qdd(n);
  for (int i = 0; i < n; ++i) {
    const ArticulatedBody& a = L[i];
    acceleration += a.c;
    qdd[i] = (a.u - a.U.dot(acceleration)) * a.inverse_D;  // a product: pass 3 is a chain, a division its latency
    acceleration += a.S * qdd[i];
  }
  return qdd;
}

Eigen::VectorXd forward_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& tau) {
  return forward_dynamics(RigidBodyModel(robot), q, qd, tau);
}

}  // namespace trajan
