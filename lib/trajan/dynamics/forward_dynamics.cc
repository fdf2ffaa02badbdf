#include "trajan/dynamics/forward_dynamics.h"

#include <array>
#include <vector>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/lie/so3.h"
#include "trajan/robot/kinematics.h"

namespace trajan {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

// Spatial vectors are [angular; linear] at the link origin in link coordinates (as link_motion.h).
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

// The link's spatial inertia about its origin from (m, h, I_o): I [w; v] = [I_o w + h x v; m v - h x w].
Matrix6 spatial_inertia(const InertialParameters& p) {
  Matrix6 I;
  const Eigen::Matrix3d H = so3::hat(p.first_moment);
  I << p.inertia, H, H.transpose(), p.mass * Eigen::Matrix3d::Identity();
  return I;
}

// Link i's origin and axes in its parent's (R, p). A motion vector into the link: w' = R^T w, v' = R^T (v - p x w);
// a force vector to the parent: n' = R n + p x (R f), f' = R f (the transpose: Featherstone (2.24)).
Vector6 motion_to_link(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const Vector6& m) {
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
// X^T I X: an inertia in link coordinates about the link origin, expressed in the parent's about its origin. Each
// 3 x 3 block rotated by R, then shifted by P = [p]x: A - B P + P B^T - P C P, B + P C, C (cheaper than 6 x 6
// products; Featherstone (2.66)).
Matrix6 inertia_to_parent(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, const Matrix6& I) {
  const Eigen::Matrix3d A = R * I.topLeftCorner<3, 3>() * R.transpose();
  const Eigen::Matrix3d B = R * I.topRightCorner<3, 3>() * R.transpose();
  const Eigen::Matrix3d C = R * I.bottomRightCorner<3, 3>() * R.transpose();
  const Eigen::Matrix3d P = so3::hat(p), PC = P * C, shifted_B = B + PC;
  Matrix6 r;
  r << A - B * P + P * B.transpose() - PC * P, shifted_B, shifted_B.transpose(), C;
  return r;
}

struct ArticulatedLink {
  Eigen::Matrix3d R;  // the link's axes in its parent's
  Eigen::Vector3d p;  // its origin there
  Vector6 S;          // motion subspace
  Vector6 v, c;       // velocity, velocity-product acceleration v x m (S qd)
  Matrix6 IA;         // articulated inertia
  Vector6 pA;         // articulated bias force
  Vector6 U;          // IA S
  double D = 0, u = 0;
};

constexpr int kInline = 12;  // fixed storage for the usual chain lengths (it runs in every simulation step)

}  // namespace

Eigen::VectorXd forward_dynamics(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& tau) {
  const int n = robot.num_joints();
  std::array<ArticulatedLink, kInline> inline_links;
  std::vector<ArticulatedLink> heap_links(n > kInline ? n : 0);
  ArticulatedLink* L = n > kInline ? heap_links.data() : inline_links.data();
  // Pass 1, outwards: velocities, velocity products, the links' own inertias and bias forces (7.1)-(7.3).
  Vector6 v_parent = Vector6::Zero();
  for (int i = 0; i < n; ++i) {
    ArticulatedLink& a = L[i];
    const Link& link = robot.links[static_cast<std::size_t>(i)];
    const Frame<double> T = link_transform(link, q[i]);
    a.R = T.R, a.p = T.p;
    const MotionSubspace s = motion_subspace(link);
    a.S << s.angular, s.linear;
    const Vector6 joint = a.S * qd[i];
    a.v = motion_to_link(a.R, a.p, v_parent) + joint;
    a.c = cross_motion(a.v, joint);
    a.IA = spatial_inertia(inertial_parameters(link));
    a.pA = cross_force(a.v, a.IA * a.v);
    v_parent = a.v;
  }
  // Pass 2, inwards: articulated inertias and bias forces, each handed to the parent (7.4)-(7.7).
  for (int i = n - 1; i >= 0; --i) {
    ArticulatedLink& a = L[i];
    const Link& link = robot.links[static_cast<std::size_t>(i)];
    a.U = a.IA * a.S;
    a.D = a.S.dot(a.U) + link.armature;
    a.u = tau[i] - joint_friction(robot, i, qd[i]) - link.torque_offset - a.S.dot(a.pA);
    if (i > 0) {
      const Matrix6 Ia = a.IA - a.U * a.U.transpose() / a.D;
      const Vector6 pa = a.pA + Ia * a.c + a.U * (a.u / a.D);
      L[i - 1].IA += inertia_to_parent(a.R, a.p, Ia);
      L[i - 1].pA += force_to_parent(a.R, a.p, pa);
    }
  }
  // Pass 3, outwards: accelerations, the base accelerating upwards at -g (gravity for every link at no cost).
  Vector6 a_parent;
  a_parent << Eigen::Vector3d::Zero(), -robot.gravity;
  Eigen::VectorXd qdd(n);
  for (int i = 0; i < n; ++i) {
    const ArticulatedLink& a = L[i];
    const Vector6 a_in = motion_to_link(a.R, a.p, a_parent) + a.c;
    qdd[i] = (a.u - a.U.dot(a_in)) / a.D;
    a_parent = a_in + a.S * qdd[i];
  }
  return qdd;
}

}  // namespace trajan
