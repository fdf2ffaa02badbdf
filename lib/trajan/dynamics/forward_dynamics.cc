#include "trajan/dynamics/forward_dynamics.h"

#include "trajan/dynamics/chain_storage.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/lie/so3.h"

namespace trajan {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Spatial vectors are [angular; linear] at the joint frame origin in its coordinates (as link_motion.h).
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

// A spatial inertia [A B; B^T C] (A and C symmetric) about a frame's origin in its axes, held as its 3 x 3 blocks:
// the 6 x 6 products of the algorithm reduce to 3 x 3 ones (Featherstone 2008, §2.13).
struct BlockInertia {
  Eigen::Matrix3d A, B, C;

  Vector6 operator*(const Vector6& m) const {
    Vector6 r;
    r << A * m.head<3>() + B * m.tail<3>(), B.transpose() * m.head<3>() + C * m.tail<3>();
    return r;
  }
  // Column k: the force that the unit motion e_k needs.
  Vector6 column(int k) const {
    Vector6 r;
    if (k < 3) {
      r << A.col(k), B.row(k).transpose();
    } else {
      r << B.col(k - 3), C.col(k - 3);
    }
    return r;
  }
  BlockInertia& operator+=(const BlockInertia& o) {
    A += o.A, B += o.B, C += o.C;
    return *this;
  }
  // I - U U^T / D.
  BlockInertia minus_outer(const Vector6& U, double D) const {
    const Eigen::Vector3d n = U.head<3>() / D, f = U.tail<3>() / D;
    return {A - n * U.head<3>().transpose(), B - n * U.tail<3>().transpose(), C - f * U.tail<3>().transpose()};
  }
};

// The body's own spatial inertia from (m, h, I_o): I [w; v] = [I_o w + h x v; m v - h x w].
BlockInertia spatial_inertia(const InertialParameters& p) {
  return {p.inertia, so3::hat(p.first_moment), p.mass * Eigen::Matrix3d::Identity()};
}

// Body i's origin and axes in its parent's (R, p). A motion vector into the body: w' = R^T w, v' = R^T (v - p x w);
// a force vector to the parent: n' = R n + p x (R f), f' = R f (the transpose: Featherstone (2.24)).
Vector6 motion_to_body(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const Vector6& m) {
  Vector6 r;
  r << R.transpose() * m.head<3>(), R.transpose() * (m.tail<3>() - p.cross(m.head<3>()));
  return r;
}
Vector6 force_to_parent(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const Vector6& f) {
  const Eigen::Vector3d force = R * f.tail<3>();
  Vector6 r;
  r << R * f.head<3>() + p.cross(force), force;
  return r;
}

// [p] M, column by column p x M_j: a third of the multiplications of the 3 x 3 product.
Eigen::Matrix3d cross_columns(const Eigen::Vector3d& p, const Eigen::Matrix3d& M) {
  Eigen::Matrix3d r;
  for (int j = 0; j < 3; ++j) r.col(j) = p.cross(M.col(j));
  return r;
}

// X^T I X: an inertia in body coordinates about the body origin, expressed in the parent's about its origin. Each
// block rotated by R, then shifted by P = [p]: A - B P + P B^T - P C P, B + P C, C (Featherstone (2.66)), with
// -B P = (P B^T)^T and -P C P = (P (P C)^T)^T.
BlockInertia inertia_to_parent(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const BlockInertia& I) {
  const Eigen::Matrix3d A = R * I.A * R.transpose(), B = R * I.B * R.transpose(), C = R * I.C * R.transpose();
  const Eigen::Matrix3d PC = cross_columns(p, C), PBt = cross_columns(p, B.transpose());
  return {A + PBt + PBt.transpose() + cross_columns(p, PC.transpose()).transpose(), B + PC, C};
}

struct ArticulatedBody {
  Eigen::Matrix3d R;  // the body's joint frame in its parent's
  Eigen::Vector3d p;  // its origin there
  int axis = 2;       // the motion subspace is the unit vector e_axis: 2 revolute (about z), 5 prismatic (along z)
  Vector6 v, c;       // velocity, velocity-product acceleration v x m (S qd)
  BlockInertia IA;    // articulated inertia
  Vector6 pA;         // articulated bias force
  Vector6 U;          // IA S
  double D = 0, u = 0;
};

}  // namespace

Eigen::VectorXd forward_dynamics(const RigidBodyModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& qd,
                                 const Eigen::Ref<const Eigen::VectorXd>& tau) {
  const int n = model.num_joints();
  detail::ChainStorage<ArticulatedBody> L(n);
  // Pass 1, outwards: velocities, velocity products, the bodies' own inertias and bias forces (7.1)-(7.3). In joint
  // frames S is a unit vector: S qd is one entry, I S one column.
  Vector6 v_parent = Vector6::Zero();
  for (int i = 0; i < n; ++i) {
    ArticulatedBody& a = L[i];
    const RigidBody& body = model.bodies[static_cast<std::size_t>(i)];
    const Frame<double> T = body.transform(q[i]);
    a.R = T.R, a.p = T.p;
    a.axis = body.prismatic ? 5 : 2;
    Vector6 joint = Vector6::Zero();
    joint[a.axis] = qd[i];
    a.v = motion_to_body(a.R, a.p, v_parent) + joint;
    a.c = cross_motion(a.v, joint);
    a.IA = spatial_inertia(body.inertia);
    a.pA = cross_force(a.v, a.IA * a.v);
    v_parent = a.v;
  }
  // Pass 2, inwards: articulated inertias and bias forces, each handed to the parent (7.4)-(7.7).
  for (int i = n - 1; i >= 0; --i) {
    ArticulatedBody& a = L[i];
    const RigidBody& body = model.bodies[static_cast<std::size_t>(i)];
    a.U = a.IA.column(a.axis);
    a.D = a.U[a.axis] + body.armature;
    a.u = tau[i] - joint_friction(model, i, qd[i]) - body.torque_offset - a.pA[a.axis];
    if (i > 0) {
      const BlockInertia Ia = a.IA.minus_outer(a.U, a.D);
      const Vector6 pa = a.pA + Ia * a.c + a.U * (a.u / a.D);
      L[i - 1].IA += inertia_to_parent(a.R, a.p, Ia);
      L[i - 1].pA += force_to_parent(a.R, a.p, pa);
    }
  }
  // Pass 3, outwards: accelerations, the base accelerating upwards at -g (gravity for every body at no cost).
  Vector6 a_parent;
  a_parent << Eigen::Vector3d::Zero(), -model.gravity;
  Eigen::VectorXd qdd(n);
  for (int i = 0; i < n; ++i) {
    const ArticulatedBody& a = L[i];
    Vector6 a_in = motion_to_body(a.R, a.p, a_parent) + a.c;
    qdd[i] = (a.u - a.U.dot(a_in)) / a.D;
    a_in[a.axis] += qdd[i];
    a_parent = a_in;
  }
  return qdd;
}

Eigen::VectorXd forward_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& tau) {
  return forward_dynamics(RigidBodyModel(robot), q, qd, tau);
}

}  // namespace trajan
