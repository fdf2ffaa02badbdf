#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"

namespace trajan::io {
namespace {

class RobotReader {
 public:
  explicit RobotReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field, const std::string& message) const {
    std::ostringstream m;
    m << source_;
    if (node.IsDefined() && node.Mark().line >= 0) m << ":" << node.Mark().line + 1 << ":" << node.Mark().column + 1;
    m << ": " << field << ": " << message;
    throw InvalidInput(m.str());
  }

  void known(const YAML::Node& map, const std::string& field, const std::set<std::string>& names) const {
    if (!map.IsMap()) fail(map, field, "must be a mapping");
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      if (!names.count(key)) {
        std::string list;
        for (const std::string& k : names) list += (list.empty() ? "" : ", ") + k;
        fail(entry.first, field + "." + key, "unknown field (known: " + list + ")");
      }
    }
  }

  double number(const YAML::Node& node, const std::string& field, double fallback) const {
    if (!node.IsDefined()) return fallback;
    double value;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) fail(node, field, "must be a number");
    if (std::isnan(value)) fail(node, field, "must not be NaN");
    return value;
  }

  Eigen::VectorXd vector(const YAML::Node& node, const std::string& field, int size) const {
    if (!node.IsSequence() || static_cast<int>(node.size()) != size) {
      fail(node, field, "must be a list of " + std::to_string(size) + " numbers");
    }
    Eigen::VectorXd v(size);
    for (int i = 0; i < size; ++i) {
      v[i] = number(node[i], field + "[" + std::to_string(i) + "]", 0.0);
      if (!std::isfinite(v[i])) fail(node[i], field + "[" + std::to_string(i) + "]", "must be finite");
    }
    return v;
  }

 private:
  std::string source_;
};

Link parse_joint(const RobotReader& r, const YAML::Node& j, const std::string& field, bool modified) {
  r.known(j, field, {"name", "type", "d", "a", "alpha", "theta", "offset", "mass", "com", "inertia", "limits",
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
  const double d = r.number(j["d"], field + ".d", 0.0), a = r.number(j["a"], field + ".a", 0.0);
  const double alpha = r.number(j["alpha"], field + ".alpha", 0.0), theta = r.number(j["theta"], field + ".theta", 0.0);
  link.offset = r.number(j["offset"], field + ".offset", 0.0);
  if (modified) {
    set_modified_dh(link, d, a, alpha, theta);
  } else {
    set_standard_dh(link, d, a, alpha, theta);
  }
  link.mass = r.number(j["mass"], field + ".mass", 0.0);
  if (j["com"]) link.com = r.vector(j["com"], field + ".com", 3);
  if (j["inertia"]) {
    // Ixx Iyy Izz Ixy Iyz Ixz about the COM, in link frame axes (DESIGN.md).
    const Eigen::VectorXd I = r.vector(j["inertia"], field + ".inertia", 6);
    link.inertia << I[0], I[3], I[5], I[3], I[1], I[4], I[5], I[4], I[2];
  }
  if (const YAML::Node limits = j["limits"]) {
    r.known(limits, field + ".limits", {"position", "velocity", "acceleration", "jerk", "torque"});
    if (limits["position"]) {
      const Eigen::VectorXd p = r.vector(limits["position"], field + ".limits.position", 2);
      link.position_min = p[0];
      link.position_max = p[1];
    }
    link.velocity_limit = r.number(limits["velocity"], field + ".limits.velocity", INFINITY);
    link.acceleration_limit = r.number(limits["acceleration"], field + ".limits.acceleration", INFINITY);
    link.jerk_limit = r.number(limits["jerk"], field + ".limits.jerk", INFINITY);
    link.torque_limit = r.number(limits["torque"], field + ".limits.torque", INFINITY);
  }
  if (const YAML::Node friction = j["friction"]) {
    r.known(friction, field + ".friction", {"viscous", "coulomb"});
    link.viscous = r.number(friction["viscous"], field + ".friction.viscous", 0.0);
    link.coulomb = r.number(friction["coulomb"], field + ".friction.coulomb", 0.0);
  }
  link.armature = r.number(j["armature"], field + ".armature", 0.0);
  return link;
}

Robot parse_robot(const RobotReader& r, const YAML::Node& root, const std::string& source);

}  // namespace

Robot parse_robot_yaml(const std::string& text, const std::string& source) {
  const RobotReader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::ostringstream m;
    m << source << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": not valid YAML: " << e.msg;
    throw InvalidInput(m.str());
  }
  if (!root.IsMap()) r.fail(root, "robot", "must be a YAML mapping with joints");
  try {
    return parse_robot(r, root, source);
  } catch (const YAML::Exception& e) {  // e.g. a mapping where a name was expected
    std::ostringstream m;
    m << source << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": " << e.msg;
    throw InvalidInput(m.str());
  }
}

namespace {

Robot parse_robot(const RobotReader& r, const YAML::Node& root, const std::string& source) {
  r.known(root, "robot", {"name", "gravity", "convention", "joints", "tool", "coulomb_smoothing"});
  Robot robot;
  if (root["name"]) robot.name = root["name"].as<std::string>();
  if (root["gravity"]) robot.gravity = r.vector(root["gravity"], "gravity", 3);
  robot.coulomb_smoothing = r.number(root["coulomb_smoothing"], "coulomb_smoothing", robot.coulomb_smoothing);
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
    r.known(tool, "tool", {"position", "quaternion"});
    if (tool["position"]) robot.tool.translation() = r.vector(tool["position"], "tool.position", 3);
    if (tool["quaternion"]) {
      const Eigen::VectorXd q = r.vector(tool["quaternion"], "tool.quaternion", 4);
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
