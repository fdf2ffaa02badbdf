#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/urdf_chain.h"

namespace trajan::io {
namespace {

// Mass properties in some frame: mass, centre of mass, inertia about the COM.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

MassProperties of_link(const urdf::Link& link) {
  MassProperties p;
  if (!link.inertial) return p;
  const Eigen::Isometry3d T = detail::to_isometry(link.inertial->origin);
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

// What a joint's <trajan:drive> says (detail::kDriveElement).
struct DriveExtension {
  double armature = 0.0, torque_offset = 0.0;
};

double drive_attribute(const TiXmlElement& e, const char* name, const std::string& joint, const std::string& source) {
  double x = 0.0;
  const int status = e.QueryDoubleAttribute(name, &x);
  if (status == TIXML_NO_ATTRIBUTE) return 0.0;
  if (status != TIXML_SUCCESS || !std::isfinite(x)) {
    const char* text = e.Attribute(name);
    throw InvalidInput(source + ": joint '" + joint + "': " + detail::kDriveElement + " " + name + " '" + (text ? text : "") +
                       "' is not a number");
  }
  return x;
}

std::map<std::string, DriveExtension> drive_extensions(const std::string& xml, const std::string& source) {
  std::map<std::string, DriveExtension> drives;
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.RootElement();
  for (const TiXmlElement* j = robot ? robot->FirstChildElement("joint") : nullptr; j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* d = j->FirstChildElement(detail::kDriveElement);
    const char* name = j->Attribute("name");
    if (!d || !name) continue;
    drives[name] = {drive_attribute(*d, "armature", name, source), drive_attribute(*d, "torque_offset", name, source)};
  }
  return drives;
}

// TinyXML 2.6.2 (urdfdom's parser, and the one trajan edits files with) steps over a UTF-8 sequence by the length
// its first byte announces, past the end of the text where the sequence is cut short: an out-of-bounds read the URDF
// fuzzer found. So the text must be UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF) and
// without NUL bytes, which TinyXML would take for the end of the text, before a parser sees it.
void require_utf8_text(const std::string& text, const std::string& source) {
  int line = 1, column = 1;
  const auto refuse = [&](const std::string& what) {
    throw InvalidInput(source + ": line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what +
                       ": a URDF file must be UTF-8 text");
  };
  const auto byte_at = [&](std::size_t i) { return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u; };
  const auto hex = [](unsigned byte) {
    char digits[3];
    std::snprintf(digits, sizeof digits, "%02X", byte);
    return std::string(digits);
  };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned lead = byte_at(i);
    std::size_t length = 1;
    unsigned low = 0x80, high = 0xBF;  // the range of the second byte (RFC 3629, section 4)
    if (lead == 0) {
      refuse("a NUL byte");
    } else if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      if (lead == 0xE0) low = 0xA0;
      if (lead == 0xED) high = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      if (lead == 0xF0) low = 0x90;
      if (lead == 0xF4) high = 0x8F;
    } else if (lead >= 0x80) {
      refuse("byte 0x" + hex(lead) + " begins no UTF-8 sequence");
    }
    for (std::size_t k = 1; k < length; ++k) {
      const unsigned next = byte_at(i + k);
      if (k == 1 ? (next < low || next > high) : (next < 0x80 || next > 0xBF)) {
        refuse("byte 0x" + hex(lead) + " begins a UTF-8 sequence of " + std::to_string(length) +
               " bytes that is " + (i + k >= text.size() ? "cut short by the end of the file" : "broken"));
      }
    }
    if (lead == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

}  // namespace

namespace detail {

urdf::ModelInterfaceSharedPtr read_urdf_model(const std::string& xml, const std::string& source) {
  require_utf8_text(xml, source);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw InvalidInput(source + ": not a valid URDF (urdfdom could not parse it; see its message above)");
  return model;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << pose.position.x, pose.position.y, pose.position.z;
  T.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return T;
}

UrdfChain serial_chain(const urdf::ModelInterface& model, const std::string& source) {
  UrdfChain chain;
  urdf::LinkConstSharedPtr link = model.getRoot();
  if (!link) throw InvalidInput(source + ": URDF has no root link");
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms since the last moving joint
  while (true) {
    if (link->child_joints.size() > 1) {
      throw InvalidInput(source + ": link '" + link->name + "' has " + std::to_string(link->child_joints.size()) +
                         " child joints: trajan models serial chains only");
    }
    if (link->child_joints.empty()) break;
    const urdf::JointSharedPtr& joint = link->child_joints.front();
    const urdf::LinkConstSharedPtr child = model.getLink(joint->child_link_name);
    const Eigen::Isometry3d origin = to_isometry(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) {
      pending = pending * origin;
      // A fixed child belongs to the last moving link (or to the fixed base, where its mass does not matter).
      if (!chain.joints.empty()) chain.joints.back().attached.push_back({child, pending});
    } else if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS ||
               joint->type == urdf::Joint::PRISMATIC) {
      chain.joints.push_back({joint, child, pending * origin, {}});
      pending = Eigen::Isometry3d::Identity();
    } else {
      throw InvalidInput(source + ": joint '" + joint->name + "' is floating or planar: only revolute, continuous, "
                         "prismatic and fixed joints form a serial chain");
    }
    link = child;
  }
  chain.tool = pending;
  return chain;
}

}  // namespace detail

Robot parse_robot_urdf(const std::string& xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = detail::read_urdf_model(xml, source);
  const detail::UrdfChain chain = detail::serial_chain(*model, source);
  const std::map<std::string, DriveExtension> drives = drive_extensions(xml, source);
  Robot robot;
  robot.name = model->getName();
  for (const detail::UrdfMovingJoint& m : chain.joints) {
    const urdf::Joint& joint = *m.joint;
    Link l;
    l.name = joint.name;
    l.type = joint.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
    l.before = m.before;
    l.axis = Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z);
    if (l.axis.norm() == 0.0) throw InvalidInput(source + ": joint '" + joint.name + "' has a zero axis");
    l.axis.normalize();
    MassProperties p = of_link(*m.child);
    for (const detail::UrdfAttachedLink& a : m.attached) p = combined(p, of_link(*a.link), a.placement);
    l.mass = p.mass;
    l.com = p.com;
    l.inertia = p.inertia;
    if (joint.dynamics) {
      l.viscous = joint.dynamics->damping;
      l.coulomb = joint.dynamics->friction;
    }
    if (joint.limits) {
      if (joint.type != urdf::Joint::CONTINUOUS) {
        l.position_min = joint.limits->lower;
        l.position_max = joint.limits->upper;
      }
      if (joint.limits->velocity > 0.0) l.velocity_limit = joint.limits->velocity;
      if (joint.limits->effort > 0.0) l.torque_limit = joint.limits->effort;
    }
    if (const auto d = drives.find(joint.name); d != drives.end()) {
      l.armature = d->second.armature;
      l.torque_offset = d->second.torque_offset;
    }
    robot.links.push_back(l);
  }
  robot.tool = chain.tool;
  robot.validate(source);
  return robot;
}

}  // namespace trajan::io
