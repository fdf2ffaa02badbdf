#include "trajan/dynamics/regressor.h"

#include "trajan/core/error.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/link_motion.h"

namespace trajan {

Eigen::MatrixXd regressor(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd) {
  const int n = robot.num_joints();
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(n, kParametersPerLink * n);
  // One forward pass; then each unit parameter's wrench on its link, carried down the chain to every joint it
  // loads (the Newton-Euler backward pass, one column at a time): O(n^2) instead of 10 n Newton-Euler calls.
  // The pass runs in joint frames (rigid_body_model.h); a unit parameter of the link frame is, in its joint frame,
  // that unit set shifted by link_in_joint (the parameters enter linearly, so the column is that set's wrench).
  const RigidBodyModel model(robot);
  std::vector<detail::LinkMotion> links(n);
  detail::link_motions(model, q, qd, qdd, robot.gravity, links.data());
  static const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};  // Ixx, Ixy, Ixz, Iyy, Iyz, Izz
  for (int link = 0; link < n; ++link) {
    for (int k = 0; k < 10; ++k) {
      InertialParameters p;
      if (k == 0) p.mass = 1.0;
      if (k >= 1 && k <= 3) p.first_moment[k - 1] = 1.0;
      if (k >= 4) p.inertia(rows[k - 4], cols[k - 4]) = p.inertia(cols[k - 4], rows[k - 4]) = 1.0;
      const Frame<double>& L = model.bodies[static_cast<std::size_t>(link)].link_in_joint;
      shift_inertia(L.R, L.p, p.mass, p.first_moment, p.inertia);
      Eigen::Vector3d moment, force;
      detail::body_wrench(p, links[link], moment, force);
      for (int i = link; i >= 0; --i) {
        Y(i, kParametersPerLink * link + k) = detail::joint_torque(links[i], moment, force);
        if (i > 0) detail::to_parent(links[i], moment, force);
      }
    }
    Y(link, kParametersPerLink * link + 10) = qd[link];
    Y(link, kParametersPerLink * link + 11) = coulomb_shape(robot, qd[link]);
    Y(link, kParametersPerLink * link + 12) = qdd[link];
  }
  return Y;
}

Robot with_parameters(const Robot& robot, const Eigen::VectorXd& pi) {
  if (pi.size() != kParametersPerLink * robot.num_joints()) {
    throw InvalidInput("parameter vector has " + std::to_string(pi.size()) + " entries; expected " +
                       std::to_string(kParametersPerLink * robot.num_joints()));
  }
  Robot out = robot;
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Eigen::VectorXd p = pi.segment<kParametersPerLink>(kParametersPerLink * i);
    Link& l = out.links[i];
    l.mass = p[0];
    const Eigen::Vector3d h = p.segment<3>(1);
    Eigen::Matrix3d Io;
    Io << p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9];
    if (l.mass > 0.0) {
      l.com = h / l.mass;
      l.inertia = Io - l.mass * (l.com.dot(l.com) * Eigen::Matrix3d::Identity() - l.com * l.com.transpose());
    } else if (h.isZero()) {  // a massless link may still have rotational inertia (PUMA 560 link 1)
      l.com.setZero();
      l.inertia = Io;
    } else {
      throw InvalidInput("link " + std::to_string(i + 1) + " has no mass but a first moment");
    }
    l.viscous = p[10];
    l.coulomb = p[11];
    l.armature = p[12];
  }
  return out;
}

}  // namespace trajan
