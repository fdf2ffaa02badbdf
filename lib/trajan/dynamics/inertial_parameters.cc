#include "trajan/dynamics/inertial_parameters.h"

namespace trajan {

InertialParameters inertial_parameters(const Link& link) {
  const Eigen::Vector3d c = link.com;
  return {link.mass, link.mass * c,
          link.inertia + link.mass * (c.dot(c) * Eigen::Matrix3d::Identity() - c * c.transpose())};
}

Eigen::VectorXd parameter_vector(const Robot& robot) {
  Eigen::VectorXd pi(kParametersPerLink * robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Link& l = robot.links[i];
    const InertialParameters p = inertial_parameters(l);
    const Eigen::Matrix3d& I = p.inertia;
    pi.segment<kParametersPerLink>(kParametersPerLink * i) << p.mass, p.first_moment, I(0, 0), I(0, 1), I(0, 2),
        I(1, 1), I(1, 2), I(2, 2), l.viscous, l.coulomb, l.armature;
  }
  return pi;
}

}  // namespace trajan
