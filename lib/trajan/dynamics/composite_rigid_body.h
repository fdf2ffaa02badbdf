#pragma once

// The composite-rigid-body algorithm (Walker & Orin 1982; Featherstone 2008 §6.2) as a template on the scalar type,
// shared by mass_matrix (double) and the Coriolis matrix (ceres::Jet, for exact dM/dq). Internal header.

#include <vector>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/robot/kinematics.h"

namespace trajan::detail {

// M(q) for the robot's kinematics with the given inertial parameters and armatures.
template <typename S>
Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> composite_rigid_body(const Robot& robot,
                                                                      const std::vector<InertialParameters>& params,
                                                                      const Eigen::VectorXd& armature,
                                                                      const VecX<S>& q) {
  const int n = robot.num_joints();
  std::vector<Frame<S>> T(n);
  // Composite inertia of links i..n about link i's origin, in link i's coordinates: (m, h, I_o).
  std::vector<S> m(n);
  std::vector<Vec3<S>> h(n);
  std::vector<Mat3<S>> I(n);
  std::vector<Vec3<S>> s_w(n), s_v(n);
  for (int i = 0; i < n; ++i) {
    T[i] = link_transform(robot.links[i], q[i]);
    const InertialParameters& p = params[i];
    m[i] = S(p.mass);
    h[i] = p.first_moment.cast<S>();
    I[i] = p.inertia.cast<S>();
    const MotionSubspace s = motion_subspace(robot.links[i]);
    s_w[i] = s.angular.cast<S>();
    s_v[i] = s.linear.cast<S>();
  }
  auto skew = [](const Vec3<S>& x) {
    Mat3<S> k;
    k << S(0), -x.z(), x.y(), x.z(), S(0), -x.x(), -x.y(), x.x(), S(0);
    return k;
  };
  for (int i = n - 1; i > 0; --i) {
    // Express the composite body in the parent's frame: h' = R h + m p, I' = R I R^T - (p^ (Rh)^ + (Rh)^ p^) - m p^ p^.
    const Mat3<S>& R = T[i].R;
    const Vec3<S>& p = T[i].p;
    const Vec3<S> Rh = R * h[i];
    const Mat3<S> P = skew(p), H = skew(Rh);
    m[i - 1] += m[i];
    h[i - 1] += Rh + m[i] * p;
    I[i - 1] += R * I[i] * R.transpose() - (P * H + H * P) - m[i] * (P * P);
  }
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> M(n, n);
  for (int i = 0; i < n; ++i) {
    // F = I^c_i S_i, then carried down to each ancestor j: M_ij = S_j . F.
    Vec3<S> fn = I[i] * s_w[i] + h[i].cross(s_v[i]);
    Vec3<S> ff = m[i] * s_v[i] - h[i].cross(s_w[i]);
    M(i, i) = s_w[i].dot(fn) + s_v[i].dot(ff) + S(armature[i]);
    for (int j = i; j > 0; --j) {
      const Vec3<S> f = T[j].R * ff;
      fn = T[j].R * fn + T[j].p.cross(f);
      ff = f;
      M(i, j - 1) = M(j - 1, i) = s_w[j - 1].dot(fn) + s_v[j - 1].dot(ff);
    }
  }
  return M;
}

}  // namespace trajan::detail
