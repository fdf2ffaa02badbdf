#include "trajan/dynamics/coriolis_matrix.h"

#include "trajan/dynamics/chain_storage.h"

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

// A body's spatial inertia about the base origin in base coordinates, from (m, h, I_o) about its own origin in its
// own coordinates, the body at (R, p): [I_O, h_O x; -h_O x, m 1] with (m, h_O, I_O) shifted there (shift_inertia).
Matrix6 spatial_inertia(const InertialParameters& body, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  double mass = body.mass;
  Eigen::Vector3d h = body.first_moment;
  Eigen::Matrix3d I_O = body.inertia;
  shift_inertia(R, p, mass, h, I_O);
  const Eigen::Matrix3d H = skew(h);
  Matrix6 I;
  I << I_O, H, -H, mass * Eigen::Matrix3d::Identity();
  return I;
}

}  // namespace

Eigen::MatrixXd coriolis_matrix(const RigidBodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const int n = model.num_joints();
  // Per joint: its motion subspace and rate d S / dt = v_i x S_i, the composite inertia and body factor of its
  // subtree, and Ic S, Bc^T S.
  struct Joint {
    Vector6 S, Sdot, a, b;
    Matrix6 Ic, Bc;
  };
  detail::ChainStorage<Joint> J(n);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Vector6 v = Vector6::Zero();
  for (int i = 0; i < n; ++i) {
    const RigidBody& body = model.bodies[static_cast<std::size_t>(i)];
    const Frame<double> T = body.transform(q[i]);
    p += R * T.p;
    R = R * T.R;
    // The joint frame's z axis, moved from its origin p to the base origin.
    const Eigen::Vector3d z = R.col(2);
    if (body.prismatic) {
      J[i].S << Eigen::Vector3d::Zero(), z;
    } else {
      J[i].S << z, p.cross(z);
    }
    v += J[i].S * qd[i];
    J[i].Sdot = cross(v, J[i].S);
    J[i].Ic = spatial_inertia(body.inertia, R, p);
    // (v x*) I - I (v x) = -(I (v x))^T - I (v x), as v x* = -(v x)^T and I is symmetric.
    const Matrix6 G = J[i].Ic * motion_cross(v);
    J[i].Bc = 0.5 * (force_cross_bar(J[i].Ic * v) - G - G.transpose());
  }
  for (int i = n - 2; i >= 0; --i) {
    J[i].Ic += J[i + 1].Ic;
    J[i].Bc += J[i + 1].Bc;
  }
  // C_kj = S_k . (Ic_d Sdot_j + Bc_d S_j) over the links both joints move, those of the deeper joint d = max(k, j):
  // for k <= j one force per column, for k > j (Ic_k S_k) . Sdot_j + (Bc_k^T S_k) . S_j.
  Eigen::MatrixXd C(n, n);
  for (int k = 0; k < n; ++k) {
    J[k].a = J[k].Ic * J[k].S;
    J[k].b = J[k].Bc.transpose() * J[k].S;
  }
  for (int j = 0; j < n; ++j) {
    const Vector6 f = J[j].Ic * J[j].Sdot + J[j].Bc * J[j].S;
    for (int k = 0; k <= j; ++k) C(k, j) = J[k].S.dot(f);
    for (int k = j + 1; k < n; ++k) C(k, j) = J[k].a.dot(J[j].Sdot) + J[k].b.dot(J[j].S);
  }
  return C;
}

Eigen::MatrixXd coriolis_matrix(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  return coriolis_matrix(RigidBodyModel(robot), q, qd);
}

}  // namespace trajan
