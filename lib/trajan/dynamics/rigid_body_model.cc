#include "trajan/dynamics/rigid_body_model.h"

#include <Eigen/Geometry>

namespace trajan {
namespace {

Frame<double> frame_of(const Eigen::Isometry3d& T) { return {T.linear(), T.translation()}; }

// A rotation taking z onto the unit axis a (the identity for the common z axis, exactly).
Eigen::Matrix3d z_onto(const Eigen::Vector3d& a) {
  if (a == Eigen::Vector3d::UnitZ()) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).toRotationMatrix();
}

}  // namespace

RigidBodyModel::RigidBodyModel(const Robot& robot) : RigidBodyModel(robot, {}, {}) {}

RigidBodyModel::RigidBodyModel(const Robot& robot, const std::vector<InertialParameters>& link_parameters,
                               const Eigen::VectorXd& armature)
    : gravity(robot.gravity), coulomb_smoothing(robot.coulomb_smoothing) {
  const bool own = link_parameters.empty();
  Frame<double> parent_link_in_joint;  // the base: F_{-1} = G_{-1}
  bodies.reserve(robot.links.size());
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Link& link = robot.links[static_cast<std::size_t>(i)];
    const Frame<double> Q{z_onto(link.axis.normalized()), Eigen::Vector3d::Zero()};
    RigidBody b;
    b.fixed = parent_link_in_joint * frame_of(link.before) * Q;
    b.link_in_joint = Frame<double>{Q.R.transpose(), Eigen::Vector3d::Zero()} * frame_of(link.after);
    b.prismatic = link.type == JointType::kPrismatic;
    b.offset = link.offset;
    b.inertia = own ? inertial_parameters(link) : link_parameters[static_cast<std::size_t>(i)];
    shift_inertia(b.link_in_joint.R, b.link_in_joint.p, b.inertia.mass, b.inertia.first_moment, b.inertia.inertia);
    if (b.inertia.mass > 0.0) {  // the same about the centre of mass: the body's frame sits at -c from there
      b.centre_of_mass = b.inertia.first_moment / b.inertia.mass;
      InertialParameters about_centre = b.inertia;
      shift_inertia(Eigen::Matrix3d::Identity().eval(), Eigen::Vector3d(-b.centre_of_mass), about_centre.mass,
                    about_centre.first_moment, about_centre.inertia);
      b.inertia_about_centre = about_centre.inertia;
    }
    b.armature = own ? link.armature : armature[i];
    b.viscous = link.viscous;
    b.coulomb = link.coulomb;
    b.torque_offset = link.torque_offset;
    parent_link_in_joint = b.link_in_joint;
    bodies.push_back(b);
  }
}

}  // namespace trajan
