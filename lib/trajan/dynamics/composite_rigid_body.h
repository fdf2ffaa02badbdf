#pragma once

// The composite-rigid-body algorithm (Walker & Orin 1982; Featherstone 2008 §6.2) as a template on the scalar type,
// for mass_matrix (double) and its exact derivatives (ceres::Jet), on the precomputed chain (rigid_body_model.h).
// Internal header.

#include "trajan/dynamics/chain_storage.h"
#include "trajan/dynamics/rigid_body_model.h"

namespace trajan::detail {

// M(q) for the model's bodies and armatures.
template <typename S>
Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> composite_rigid_body(const RigidBodyModel& model, const VecX<S>& q) {
  const int n = model.num_joints();
  struct Composite {
    Frame<S> T;  // the body's joint frame in its parent's
    S m;         // composite inertia of bodies i..n about this joint frame's origin, in its coordinates
    Vec3<S> h;
    Mat3<S> I;
  };
  ChainStorage<Composite> c(n);
  for (int i = 0; i < n; ++i) {
    const RigidBody& body = model.bodies[static_cast<std::size_t>(i)];
    c[i] = {body.transform(q[i]), S(body.inertia.mass), body.inertia.first_moment.cast<S>(),
            body.inertia.inertia.cast<S>()};
  }
  for (int i = n - 1; i > 0; --i) {
    S m = c[i].m;
    Vec3<S> h = c[i].h;
    Mat3<S> I = c[i].I;
    shift_inertia(c[i].T.R, c[i].T.p, m, h, I);
    c[i - 1].m += m;
    c[i - 1].h += h;
    c[i - 1].I += I;
  }
  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> M(n, n);
  // S_j^T [n; f] in joint frames: the z component of the moment (revolute) or of the force (prismatic).
  const auto joint_component = [&](int j, const Vec3<S>& moment, const Vec3<S>& force) {
    return model.bodies[static_cast<std::size_t>(j)].prismatic ? force.z() : moment.z();
  };
  for (int i = 0; i < n; ++i) {
    // F = I^c_i S_i with I [w; v] = [I w + h x v; m v - h x w] and S_i = (z, 0) or (0, z); then carried down to
    // each ancestor j: M_ij = S_j . F.
    const Composite& b = c[i];
    Vec3<S> fn, ff;
    if (model.bodies[static_cast<std::size_t>(i)].prismatic) {
      fn << b.h.y(), -b.h.x(), S(0);  // h x z
      ff << S(0), S(0), b.m;
    } else {
      fn = b.I.col(2);
      ff << -b.h.y(), b.h.x(), S(0);  // -h x z
    }
    M(i, i) = joint_component(i, fn, ff) + S(model.bodies[static_cast<std::size_t>(i)].armature);
    for (int j = i; j > 0; --j) {
      const Vec3<S> f = c[j].T.R * ff;
      fn = c[j].T.R * fn + c[j].T.p.cross(f);
      ff = f;
      M(i, j - 1) = M(j - 1, i) = joint_component(j - 1, fn, ff);
    }
  }
  return M;
}

}  // namespace trajan::detail
