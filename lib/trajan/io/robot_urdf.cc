#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"

namespace trajan::io {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << pose.position.x, pose.position.y, pose.position.z;
  T.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

// Mass properties in some frame: mass, centre of mass, inertia about the COM.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

MassProperties of_link(const urdf::Link& link) {
  MassProperties p;
  if (!link.inertial) return p;
  const Eigen::Isometry3d T = to_isometry(link.inertial->origin);
  const urdf::Inertial& i = *link.inertial;
  Eigen::Matrix3d I;
  I << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  p.mass = i.mass;
  p.com = T.translation();
  p.inertia = T.linear() * I * T.linear().transpose();
  return p;
}

// The inertia of a point mass m at offset d from the reference point (parallel-axis theorem).
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

// a + b, with b given in a frame placed at T in a's frame (parallel-axis theorem about the combined COM).
MassProperties combined(const MassProperties& a, const MassProperties& b, const Eigen::Isometry3d& T) {
  const Eigen::Vector3d cb = T * b.com;
  const Eigen::Matrix3d Ib = T.linear() * b.inertia * T.linear().transpose();
  MassProperties s;
  s.mass = a.mass + b.mass;
  if (s.mass <= 0.0) return s;
  s.com = (a.mass * a.com + b.mass * cb) / s.mass;
  s.inertia = a.inertia + point_inertia(a.mass, a.com - s.com) + Ib + point_inertia(b.mass, cb - s.com);
  return s;
}

}  // namespace

Robot parse_robot_urdf(const std::string& xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw InvalidInput(source + ": not a valid URDF (urdfdom could not parse it; see its message above)");
  Robot robot;
  robot.name = model->getName();
  urdf::LinkConstSharedPtr link = model->getRoot();
  if (!link) throw InvalidInput(source + ": URDF has no root link");
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms since the last moving joint
  while (true) {
    if (link->child_joints.size() > 1) {
      throw InvalidInput(source + ": link '" + link->name + "' has " + std::to_string(link->child_joints.size()) +
                         " child joints: trajan models serial chains only");
    }
    if (link->child_joints.empty()) break;
    const urdf::JointSharedPtr& joint = link->child_joints.front();
    const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
    const Eigen::Isometry3d origin = to_isometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) {
      pending = pending * origin;
      // A fixed child's mass belongs to the last moving link (or to the fixed base, where it does not matter).
      if (!robot.links.empty()) {
        Link& last = robot.links.back();
        const MassProperties merged = combined({last.mass, last.com, last.inertia}, of_link(*child), pending);
        last.mass = merged.mass;
        last.com = merged.com;
        last.inertia = merged.inertia;
      }
      link = child;
      continue;
    }
    Link l;
    l.name = joint->name;
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
      l.type = JointType::kRevolute;
    } else if (joint->type == urdf::Joint::PRISMATIC) {
      l.type = JointType::kPrismatic;
    } else {
      throw InvalidInput(source + ": joint '" + joint->name + "' is floating or planar: only revolute, continuous, "
                         "prismatic and fixed joints form a serial chain");
    }
    l.before = pending * origin;
    pending = Eigen::Isometry3d::Identity();
    l.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (l.axis.norm() == 0.0) throw InvalidInput(source + ": joint '" + joint->name + "' has a zero axis");
    l.axis.normalize();
    const MassProperties p = of_link(*child);
    l.mass = p.mass;
    l.com = p.com;
    l.inertia = p.inertia;
    if (joint->dynamics) {
      l.viscous = joint->dynamics->damping;
      l.coulomb = joint->dynamics->friction;
    }
    if (joint->limits) {
      if (joint->type != urdf::Joint::CONTINUOUS) {
        l.position_min = joint->limits->lower;
        l.position_max = joint->limits->upper;
      }
      if (joint->limits->velocity > 0.0) l.velocity_limit = joint->limits->velocity;
      if (joint->limits->effort > 0.0) l.torque_limit = joint->limits->effort;
    }
    robot.links.push_back(l);
    link = child;
  }
  robot.tool = pending;
  robot.validate(source);
  return robot;
}

}  // namespace trajan::io
