#include "trajan/dynamics/coriolis_matrix.h"

#include <vector>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/robot/kinematics.h"

namespace trajan {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d k;
  k << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return k;
}

// Spatial vectors in base coordinates about the base origin, angular part first (Featherstone 2008, ch. 2).
// v x (motion): [w x, 0; u x, w x] for v = [w; u].
Matrix6 motion_cross(const Vector6& v) {
  Matrix6 X = Matrix6::Zero();
  const Eigen::Matrix3d W = skew(v.head<3>());
  X.topLeftCorner<3, 3>() = W;
  X.bottomRightCorner<3, 3>() = W;
  X.bottomLeftCorner<3, 3>() = skew(v.tail<3>());
  return X;
}

// v x m without the matrix: [w x m_w; u x m_w + w x m_u].
Vector6 cross(const Vector6& v, const Vector6& m) {
  Vector6 r;
  r << v.head<3>().cross(m.head<3>()), v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  return r;
}

// f xbar*: the matrix with (f xbar*) v = v x* f, for f = [n; f_l]: [-n x, -f_l x; -f_l x, 0].
Matrix6 force_cross_bar(const Vector6& f) {
  Matrix6 X = Matrix6::Zero();
  const Eigen::Matrix3d F = skew(f.tail<3>());
  X.topLeftCorner<3, 3>() = -skew(f.head<3>());
  X.topRightCorner<3, 3>() = -F;
  X.bottomLeftCorner<3, 3>() = -F;
  return X;
}

// A link's spatial inertia about the base origin in base coordinates, from (m, h, I_o) about its own origin in its
// own coordinates, the link at (R, p): [I_O, h_O x; -h_O x, m 1] with h_O = R h + m p and I_O = R I_o R^T -
// (p^ (Rh)^ + (Rh)^ p^) - m p^ p^ (the parallel-axis step of the composite-rigid-body algorithm).
Matrix6 spatial_inertia(const InertialParameters& link, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  const Eigen::Vector3d Rh = R * link.first_moment;
  const Eigen::Matrix3d P = skew(p), H = skew(Rh), h_O = skew(Rh + link.mass * p);
  Matrix6 I;
  I.topLeftCorner<3, 3>() = R * link.inertia * R.transpose() - (P * H + H * P) - link.mass * (P * P);
  I.topRightCorner<3, 3>() = h_O;
  I.bottomLeftCorner<3, 3>() = -h_O;
  I.bottomRightCorner<3, 3>() = link.mass * Eigen::Matrix3d::Identity();
  return I;
}

}  // namespace

Eigen::MatrixXd coriolis_matrix(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = robot.num_joints();
  std::vector<Vector6> S(n), Sdot(n);  // joint motion subspaces and their rates d S / dt = v_i x S_i
  std::vector<Matrix6> Ic(n), Bc(n);   // composite inertias and body factors of each joint's subtree
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Vector6 v = Vector6::Zero();
  for (int i = 0; i < n; ++i) {
    const Link& link = robot.links[i];
    const Frame<double> T = link_transform(link, q[i]);
    p += R * T.p;
    R = R * T.R;
    const MotionSubspace s = motion_subspace(link);
    const Eigen::Vector3d w = R * s.angular;
    S[i] << w, R * s.linear + p.cross(w);  // moved from the link origin p to the base origin
    v += S[i] * qd[i];
    Sdot[i] = cross(v, S[i]);
    Ic[i] = spatial_inertia(inertial_parameters(link), R, p);
    // (v x*) I - I (v x) = -(I (v x))^T - I (v x), as v x* = -(v x)^T and I is symmetric.
    const Matrix6 G = Ic[i] * motion_cross(v);
    Bc[i] = 0.5 * (force_cross_bar(Ic[i] * v) - G - G.transpose());
  }
  for (int i = n - 2; i >= 0; --i) {
    Ic[i] += Ic[i + 1];
    Bc[i] += Bc[i + 1];
  }
  // C_kj = S_k . (Ic_d Sdot_j + Bc_d S_j) over the links both joints move, those of the deeper joint d = max(k, j):
  // for k <= j one force per column, for k > j (Ic_k S_k) . Sdot_j + (Bc_k^T S_k) . S_j.
  Eigen::MatrixXd C(n, n);
  std::vector<Vector6> a(n), b(n);
  for (int k = 0; k < n; ++k) {
    a[k] = Ic[k] * S[k];
    b[k] = Bc[k].transpose() * S[k];
  }
  for (int j = 0; j < n; ++j) {
    const Vector6 f = Ic[j] * Sdot[j] + Bc[j] * S[j];
    for (int k = 0; k <= j; ++k) C(k, j) = S[k].dot(f);
    for (int k = j + 1; k < n; ++k) C(k, j) = a[k].dot(Sdot[j]) + b[k].dot(S[j]);
  }
  return C;
}

}  // namespace trajan
