#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/yaml_reader.h"

namespace trajan::io {
namespace {

Link parse_joint(const YamlReader& r, const YAML::Node& j, const std::string& field, bool modified) {
  r.only_known_fields(j, field, {"name", "type", "d", "a", "alpha", "theta", "offset", "mass", "com", "inertia", "limits",
                     "friction", "armature"});
  Link link;
  if (j["name"]) link.name = j["name"].as<std::string>();
  const std::string type = j["type"] ? j["type"].as<std::string>() : "revolute";
  if (type == "revolute") {
    link.type = JointType::kRevolute;
  } else if (type == "prismatic") {
    link.type = JointType::kPrismatic;
  } else {
    r.fail(j["type"], field + ".type", "'" + type + "' is not revolute or prismatic");
  }
  const double d = r.number_or(j["d"], field + ".d", 0.0), a = r.number_or(j["a"], field + ".a", 0.0);
  const double alpha = r.number_or(j["alpha"], field + ".alpha", 0.0), theta = r.number_or(j["theta"], field + ".theta", 0.0);
  link.offset = r.number_or(j["offset"], field + ".offset", 0.0);
  if (modified) {
    set_modified_dh(link, d, a, alpha, theta);
  } else {
    set_standard_dh(link, d, a, alpha, theta);
  }
  link.mass = r.number_or(j["mass"], field + ".mass", 0.0);
  if (j["com"]) link.com = r.vector(j["com"], field + ".com", 3, false);
  if (j["inertia"]) {
    // Ixx Iyy Izz Ixy Iyz Ixz about the COM, in link frame axes (DESIGN.md).
    const Eigen::VectorXd I = r.vector(j["inertia"], field + ".inertia", 6, false);
    link.inertia << I[0], I[3], I[5], I[3], I[1], I[4], I[5], I[4], I[2];
  }
  if (const YAML::Node limits = j["limits"]) {
    r.only_known_fields(limits, field + ".limits", {"position", "velocity", "acceleration", "jerk", "torque"});
    if (limits["position"]) {
      const Eigen::VectorXd p = r.vector(limits["position"], field + ".limits.position", 2, false);
      link.position_min = p[0];
      link.position_max = p[1];
    }
    link.velocity_limit = r.number_or(limits["velocity"], field + ".limits.velocity", INFINITY);
    link.acceleration_limit = r.number_or(limits["acceleration"], field + ".limits.acceleration", INFINITY);
    link.jerk_limit = r.number_or(limits["jerk"], field + ".limits.jerk", INFINITY);
    link.torque_limit = r.number_or(limits["torque"], field + ".limits.torque", INFINITY);
  }
  if (const YAML::Node friction = j["friction"]) {
    r.only_known_fields(friction, field + ".friction", {"viscous", "coulomb"});
    link.viscous = r.number_or(friction["viscous"], field + ".friction.viscous", 0.0);
    link.coulomb = r.number_or(friction["coulomb"], field + ".friction.coulomb", 0.0);
  }
  link.armature = r.number_or(j["armature"], field + ".armature", 0.0);
  return link;
}

Robot parse_robot(const YamlReader& r, const YAML::Node& root, const std::string& source);

}  // namespace

Robot parse_robot_yaml(const std::string& text, const std::string& source) {
  const YamlReader r(source);
  const YAML::Node root = r.load(text);
  if (!root.IsMap()) r.fail(root, "robot", "must be a YAML mapping with joints");
  try {
    return parse_robot(r, root, source);
  } catch (const YAML::Exception& e) {  // e.g. a mapping where a name was expected
    r.rethrow(e);
  }
}

namespace {

Robot parse_robot(const YamlReader& r, const YAML::Node& root, const std::string& source) {
  r.only_known_fields(root, "robot", {"name", "gravity", "convention", "joints", "tool", "coulomb_smoothing"});
  Robot robot;
  if (root["name"]) robot.name = root["name"].as<std::string>();
  if (root["gravity"]) robot.gravity = r.vector(root["gravity"], "gravity", 3, false);
  robot.coulomb_smoothing = r.number_or(root["coulomb_smoothing"], "coulomb_smoothing", robot.coulomb_smoothing);
  const std::string convention = root["convention"] ? root["convention"].as<std::string>() : "standard";
  if (convention != "standard" && convention != "modified") {
    r.fail(root["convention"], "convention", "'" + convention + "' is not standard or modified");
  }
  const YAML::Node joints = root["joints"];
  if (!joints.IsSequence() || joints.size() == 0) r.fail(joints.IsDefined() ? joints : root, "joints", "must be a non-empty list");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    robot.links.push_back(parse_joint(r, joints[i], "joints[" + std::to_string(i) + "]", convention == "modified"));
  }
  if (const YAML::Node tool = root["tool"]) {
    r.only_known_fields(tool, "tool", {"position", "quaternion"});
    if (tool["position"]) robot.tool.translation() = r.vector(tool["position"], "tool.position", 3, false);
    if (tool["quaternion"]) {
      const Eigen::VectorXd q = r.vector(tool["quaternion"], "tool.quaternion", 4, false);
      if (std::abs(q.norm() - 1.0) > 1e-6) r.fail(tool["quaternion"], "tool.quaternion", "must be a unit quaternion [w, x, y, z]");
      robot.tool.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    }
  }
  robot.validate(source);
  return robot;
}

}  // namespace

Robot load_robot(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot open the robot file");
  std::ostringstream text;
  text << in.rdbuf();
  const bool urdf = path.size() >= 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;
  return urdf ? parse_robot_urdf(text.str(), path) : parse_robot_yaml(text.str(), path);
}

}  // namespace trajan::io
