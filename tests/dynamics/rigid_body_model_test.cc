// The precomputed chain (rigid_body_model.h) turns every joint axis onto z of a joint frame. The shipped robots all
// turn about z already; these chains have joints about and along arbitrary axes, fixed rotations before and after,
// and bodies with arbitrary inertias, and are checked against what the kinematics alone implies: the kinetic
// energy 1/2 qd^T M qd and the gravity torques dV/dq by differences of the link frames, and Newton-Euler against
// M qdd + C qd + N with the Coriolis matrix of its own algorithm in base coordinates.

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <random>

#include "support/robots.h"
#include "trajan/dynamics/coriolis_matrix.h"
#include "trajan/dynamics/forward_dynamics.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/robot/kinematics.h"

using namespace trajan;
using namespace trajan::test;

namespace {

Eigen::Vector3d random_unit(std::mt19937& rng) { return random_vector(rng, 3, 1.0).normalized(); }

Eigen::Isometry3d random_isometry(std::mt19937& rng) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(random_vector(rng, 1, 3.0)[0], random_unit(rng)).toRotationMatrix();
  T.translation() = random_vector(rng, 3, 0.4);
  return T;
}

// n joints, one in three prismatic, every axis, offset and fixed transform random; bodies with a random mass,
// centre of mass and positive definite inertia; friction, armature and torque offsets on every joint.
Robot random_chain(std::mt19937& rng, int n) {
  Robot r;
  r.name = "random";
  for (int i = 0; i < n; ++i) {
    Link l;
    l.name = "link" + std::to_string(i + 1);
    l.type = rng() % 3 == 0 ? JointType::kPrismatic : JointType::kRevolute;
    l.before = random_isometry(rng);
    l.after = random_isometry(rng);
    l.axis = random_unit(rng);
    l.offset = random_vector(rng, 1, 1.0)[0];
    l.mass = 0.5 + 4.0 * std::abs(random_vector(rng, 1, 1.0)[0]);
    l.com = random_vector(rng, 3, 0.3);
    const Eigen::Matrix3d A = Eigen::Matrix3d::Random() * 0.3;
    l.inertia = A * A.transpose() + 0.01 * Eigen::Matrix3d::Identity();
    r.links.push_back(l);
  }
  return with_joint_losses(r);
}

// Each link's centre of mass and axes in the base frame at q.
struct LinkPlacement {
  Eigen::Vector3d com;
  Eigen::Matrix3d R;
};
std::vector<LinkPlacement> placements(const Robot& r, const Eigen::VectorXd& q) {
  std::vector<LinkPlacement> out;
  const std::vector<Frame<double>> frames = link_frames<double>(r, q);
  for (int i = 0; i < r.num_joints(); ++i) {
    out.push_back({frames[i].R * r.links[i].com + frames[i].p, frames[i].R});
  }
  return out;
}

// 1/2 sum (m |v_c|^2 + w^T R I_c R^T w), the velocities by central differences of the placements along qd.
double kinetic_energy(const Robot& r, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const double h = 1e-6;
  const std::vector<LinkPlacement> ahead = placements(r, q + h * qd), behind = placements(r, q - h * qd),
                                   now = placements(r, q);
  double T = 0.0;
  for (int i = 0; i < r.num_joints(); ++i) {
    const Eigen::Vector3d v = (ahead[i].com - behind[i].com) / (2 * h);
    const Eigen::Matrix3d turn = ahead[i].R * behind[i].R.transpose();  // exp(2 h [w])
    const Eigen::Vector3d w = Eigen::AngleAxisd(turn).angle() * Eigen::AngleAxisd(turn).axis() / (2 * h);
    const Link& l = r.links[i];
    T += 0.5 * (l.mass * v.squaredNorm() + w.dot(now[i].R * l.inertia * now[i].R.transpose() * w));
  }
  return T;
}

double potential_energy(const Robot& r, const Eigen::VectorXd& q) {
  double V = 0.0;
  const std::vector<LinkPlacement> p = placements(r, q);
  for (int i = 0; i < r.num_joints(); ++i) V -= r.links[i].mass * r.gravity.dot(p[i].com);
  return V;
}

}  // namespace

TEST_CASE("joints about and along arbitrary axes: M, N and Newton-Euler against the energies of the link frames, "
          "forward dynamics and the regressor consistent (60 random chains of 2-7 joints)",
          "[dynamics][random]") {
  std::mt19937 rng(2212);
  for (int chain = 0; chain < 60; ++chain) {
    const int n = 2 + static_cast<int>(rng() % 6);
    const Robot r = random_chain(rng, n);
    const RigidBodyModel model(r);
    const Eigen::VectorXd q = random_vector(rng, n, 2.0), qd = random_vector(rng, n, 1.5),
                          qdd = random_vector(rng, n, 3.0);
    INFO("chain " << chain << ", " << n << " joints: q = " << q.transpose() << ", qd = " << qd.transpose());
    const Eigen::MatrixXd M = mass_matrix(model, q);
    // The kinetic energy 1/2 qd^T (M - armature) qd: the armature is a rotor's, not a link's.
    Eigen::VectorXd armature(n);
    for (int i = 0; i < n; ++i) armature[i] = r.links[i].armature;
    const double T = 0.5 * qd.dot((M - Eigen::MatrixXd(armature.asDiagonal())) * qd);
    CHECK(std::abs(T - kinetic_energy(r, q, qd)) < 1e-7 * std::max(1.0, T));
    // N = dV/dq by central differences.
    const Eigen::VectorXd N = gravity_torques(model, q);
    for (int k = 0; k < n; ++k) {
      const double h = 1e-6;
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k) * h;
      const double dV = (potential_energy(r, q + e) - potential_energy(r, q - e)) / (2 * h);
      CHECK(std::abs(N[k] - dV) < 1e-6 * std::max(1.0, N.norm()));
    }
    // Newton-Euler = M qdd + C qd + N + friction and offsets, C by the base-coordinate recursion.
    const Eigen::VectorXd tau = inverse_dynamics(model, q, qd, qdd);
    const Eigen::VectorXd sum = M * qdd + coriolis_matrix(r, q, qd) * qd + N + joint_side_torques(model, qd);
    CHECK((tau - sum).norm() < 1e-10 * std::max(1.0, tau.norm()));
    CHECK((forward_dynamics(model, q, qd, tau) - qdd).norm() < 1e-9 * std::max(1.0, qdd.norm()));
    Eigen::VectorXd offsets(n);
    for (int i = 0; i < n; ++i) offsets[i] = r.links[i].torque_offset;
    CHECK((regressor(r, q, qd, qdd) * parameter_vector(r) + offsets - tau).norm() < 1e-10 * std::max(1.0, tau.norm()));
    // The robot's functions build the same model.
    CHECK((inverse_dynamics(r, q, qd, qdd) - tau).norm() == 0.0);
  }
}
