#include <tinyxml.h>

#include <map>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/trajectory_csv.h"
#include "trajan/io/urdf_chain.h"

namespace trajan::io {
namespace {

// The elements of the document by name ("link" or "joint" children of <robot>).
std::map<std::string, TiXmlElement*> elements(TiXmlElement& robot, const char* kind) {
  std::map<std::string, TiXmlElement*> out;
  for (TiXmlElement* e = robot.FirstChildElement(kind); e; e = e->NextSiblingElement(kind)) {
    if (const char* name = e->Attribute("name")) out[name] = e;
  }
  return out;
}

// The element urdfdom read as that link or joint. urdfdom and TinyXML can disagree on malformed XML (a broken
// comment one of them skips): then the file cannot be rewritten safely.
TiXmlElement& element(const std::map<std::string, TiXmlElement*>& found, const char* kind, const std::string& name,
                      const std::string& source) {
  const auto it = found.find(name);
  if (it == found.end()) {
    throw InvalidInput(source + ": " + kind + " '" + name + "' that urdfdom reads is not a <" + kind + "> element of " +
                       "<robot> to TinyXML (malformed XML, e.g. a broken comment): the file cannot be rewritten");
  }
  return *it->second;
}

// The first child element of that name, created at the end when there is none.
TiXmlElement& child(TiXmlElement& parent, const char* name) {
  if (TiXmlElement* e = parent.FirstChildElement(name)) return *e;
  parent.LinkEndChild(new TiXmlElement(name));
  return *parent.LastChild()->ToElement();
}

void remove_children(TiXmlElement& parent, const char* name) {
  while (TiXmlElement* e = parent.FirstChildElement(name)) parent.RemoveChild(e);
}

// <inertial> of the link: mass, centre of mass and inertia about it, in the link frame's axes.
void set_inertial(TiXmlElement& link, const Link& l) {
  remove_children(link, "inertial");
  TiXmlElement inertial("inertial");
  TiXmlElement origin("origin");
  origin.SetAttribute("xyz", format_number(l.com.x()) + " " + format_number(l.com.y()) + " " + format_number(l.com.z()));
  origin.SetAttribute("rpy", "0 0 0");
  inertial.InsertEndChild(origin);
  TiXmlElement mass("mass");
  mass.SetAttribute("value", format_number(l.mass));
  inertial.InsertEndChild(mass);
  TiXmlElement inertia("inertia");
  const Eigen::Matrix3d& I = l.inertia;
  for (const auto& [name, value] : {std::pair{"ixx", I(0, 0)}, std::pair{"ixy", I(0, 1)}, std::pair{"ixz", I(0, 2)},
                                    std::pair{"iyy", I(1, 1)}, std::pair{"iyz", I(1, 2)}, std::pair{"izz", I(2, 2)}}) {
    inertia.SetAttribute(name, format_number(value));
  }
  inertial.InsertEndChild(inertia);
  // First in the link, where URDF files keep it (InsertBeforeChild and InsertEndChild copy the element).
  if (link.FirstChild()) {
    link.InsertBeforeChild(link.FirstChild(), inertial);
  } else {
    link.InsertEndChild(inertial);
  }
}

}  // namespace

std::string robot_urdf(const Robot& robot, const std::string& original_xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = detail::read_urdf_model(original_xml, source);
  const detail::UrdfChain chain = detail::serial_chain(*model, source);
  if (static_cast<int>(chain.joints.size()) != robot.num_joints()) {
    throw InvalidInput(source + ": has " + std::to_string(chain.joints.size()) + " moving joints; the robot to write has " +
                       std::to_string(robot.num_joints()));
  }
  TiXmlDocument doc;
  doc.Parse(original_xml.c_str());
  TiXmlElement* root = doc.RootElement();
  if (doc.Error() || !root) throw InvalidInput(source + ": " + doc.ErrorDesc());
  std::map<std::string, TiXmlElement*> links = elements(*root, "link"), joints = elements(*root, "joint");
  bool extension = false;
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Link& l = robot.links[i];
    const detail::UrdfMovingJoint& m = chain.joints[i];
    if (m.joint->name != l.name) {
      throw InvalidInput(source + ": joint " + std::to_string(i + 1) + " is '" + m.joint->name + "', the robot's is '" +
                         l.name + "'");
    }
    // The moving link carries the whole rigid body; what its fixed attachments carried is in it now.
    set_inertial(element(links, "link", m.child->name, source), l);
    for (const detail::UrdfAttachedLink& a : m.attached) {
      TiXmlElement& attached = element(links, "link", a.link->name, source);
      if (!attached.FirstChildElement("inertial")) continue;
      remove_children(attached, "inertial");
      attached.LinkEndChild(new TiXmlComment((" inertial merged into link " + m.child->name + " by trajan ").c_str()));
    }
    TiXmlElement& joint = element(joints, "joint", m.joint->name, source);
    TiXmlElement& dynamics = child(joint, "dynamics");
    dynamics.SetAttribute("damping", format_number(l.viscous));
    dynamics.SetAttribute("friction", format_number(l.coulomb));
    if (l.armature != 0.0 || l.torque_offset != 0.0 || joint.FirstChildElement(detail::kDriveElement)) {
      TiXmlElement& drive = child(joint, detail::kDriveElement);
      drive.SetAttribute("armature", format_number(l.armature));
      drive.SetAttribute("torque_offset", format_number(l.torque_offset));
      extension = true;
    }
  }
  if (extension) root->SetAttribute("xmlns:trajan", detail::kTrajanNamespace);
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return printer.Str();
}

}  // namespace trajan::io
