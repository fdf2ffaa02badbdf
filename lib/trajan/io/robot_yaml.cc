#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/text_file.h"
#include "trajan/io/yaml_reader.h"
#include "trajan/robot/motor_rating.h"

namespace trajan::io {
namespace {

// A motor catalogue (data/motors/): per series the speed and acceleration ratings, and the range of rated torques.
struct CatalogueSeries {
  MotorRating rating;  // rated_torque and gear_ratio unset
  double torque_min = 0.0, torque_max = 0.0;  // [N m]
};
using MotorCatalogue = std::map<std::string, CatalogueSeries>;

MotorCatalogue load_catalogue(const YamlReader& robot_reader, const YAML::Node& node, const std::string& source) {
  const std::filesystem::path given = robot_reader.text(node, "motor_catalogue");
  const std::filesystem::path path = given.is_absolute() ? given : std::filesystem::path(source).parent_path() / given;
  std::string text;
  try {
    text = read_text_file(path.string(), "the motor catalogue", kMaxDescriptionBytes);
  } catch (const InvalidInput& e) {
    robot_reader.fail(node, "motor_catalogue", e.what());
  }
  const YamlReader r(path.string());
  const YAML::Node root = r.load(text);
  r.only_known_fields(root, "", {"source", "series"});
  MotorCatalogue catalogue;
  for (const auto& entry : root["series"]) {
    const std::string name = entry.first.as<std::string>(), field = "series." + name;
    const YAML::Node s = entry.second;
    r.only_known_fields(s, field, {"capacity", "inertia", "rated_torque", "peak_torque", "rated_speed_rpm",
                                   "max_speed_rpm", "rated_acceleration", "power_w"});
    CatalogueSeries c;
    c.rating.rated_speed_rpm = r.finite(s["rated_speed_rpm"], field + ".rated_speed_rpm");
    c.rating.max_speed_rpm = r.number_or(s["max_speed_rpm"], field + ".max_speed_rpm", 0.0);
    c.rating.rated_acceleration = r.finite(s["rated_acceleration"], field + ".rated_acceleration");
    const Eigen::VectorXd torque = r.vector(s["rated_torque"], field + ".rated_torque", 2, false);
    c.torque_min = torque[0];
    c.torque_max = torque[1];
    catalogue[name] = c;
  }
  return catalogue;
}

// The joint's motor: ratings given directly, or a catalogue series and the rated torque; the joint limits follow
// (motor_rating.h). A limit also given under limits: is a contradiction, refused.
void apply_motor(const YamlReader& r, const YAML::Node& m, const std::string& field, const MotorCatalogue* catalogue,
                 const YAML::Node& limits, Link& link) {
  r.only_known_fields(m, field, {"series", "rated_speed_rpm", "max_speed_rpm", "rated_acceleration", "rated_torque",
                                 "peak_torque", "gear_ratio"});
  MotorRating motor;
  if (m["series"]) {
    const std::string series = r.text(m["series"], field + ".series");
    if (catalogue == nullptr) r.fail(m["series"], field + ".series", "needs motor_catalogue: at the top of the robot file");
    const auto it = catalogue->find(series);
    if (it == catalogue->end()) r.fail(m["series"], field + ".series", "'" + series + "' is not in the motor catalogue");
    motor = it->second.rating;
    motor.rated_torque = r.finite(m["rated_torque"], field + ".rated_torque");
    if (motor.rated_torque < it->second.torque_min || motor.rated_torque > it->second.torque_max) {
      std::ostringstream why;
      why << "= " << motor.rated_torque << " N m is outside series " << series << "'s range [" << it->second.torque_min
          << ", " << it->second.torque_max << "] N m";
      r.fail(m["rated_torque"], field + ".rated_torque", why.str());
    }
  }
  motor.rated_speed_rpm = r.number_or(m["rated_speed_rpm"], field + ".rated_speed_rpm", motor.rated_speed_rpm);
  motor.max_speed_rpm = r.number_or(m["max_speed_rpm"], field + ".max_speed_rpm", motor.max_speed_rpm);
  motor.rated_acceleration = r.number_or(m["rated_acceleration"], field + ".rated_acceleration", motor.rated_acceleration);
  motor.rated_torque = r.number_or(m["rated_torque"], field + ".rated_torque", motor.rated_torque);
  motor.peak_torque = r.number_or(m["peak_torque"], field + ".peak_torque", motor.peak_torque);
  motor.gear_ratio = r.number_or(m["gear_ratio"], field + ".gear_ratio", motor.gear_ratio);
  try {
    motor.validate(field);
  } catch (const InvalidInput& e) {
    throw InvalidInput(r.source() + ": " + e.what());
  }
  for (const char* limit : {"velocity", "acceleration", "torque"}) {
    if (limits && limits[limit]) {
      r.fail(limits[limit], field.substr(0, field.rfind('.')) + ".limits." + limit,
             "is also set by the joint's motor: give one or the other");
    }
  }
  const JointRatings joint = joint_ratings(motor);
  link.velocity_limit = joint.velocity;
  link.acceleration_limit = joint.acceleration;
  link.torque_limit = joint.torque;
}

Link parse_joint(const YamlReader& r, const YAML::Node& j, const std::string& field, bool modified,
                 const MotorCatalogue* catalogue) {
  r.only_known_fields(j, field, {"name", "type", "d", "a", "alpha", "theta", "offset", "mass", "com", "inertia", "limits",
                     "friction", "armature", "torque_offset", "motor"});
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
  link.torque_offset = r.number_or(j["torque_offset"], field + ".torque_offset", 0.0);
  if (j["motor"]) apply_motor(r, j["motor"], field + ".motor", catalogue, j["limits"], link);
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
  r.only_known_fields(root, "robot", {"name", "gravity", "convention", "joints", "tool", "coulomb_smoothing",
                                      "motor_catalogue"});
  std::optional<MotorCatalogue> catalogue;
  if (root["motor_catalogue"]) catalogue = load_catalogue(r, root["motor_catalogue"], source);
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
    robot.links.push_back(parse_joint(r, joints[i], "joints[" + std::to_string(i) + "]", convention == "modified",
                                      catalogue ? &*catalogue : nullptr));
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
  const std::string text = read_text_file(path, "the robot file", kMaxDescriptionBytes);
  const bool urdf = path.size() >= 5 && path.compare(path.size() - 5, 5, ".urdf") == 0;
  return urdf ? parse_robot_urdf(text, path) : parse_robot_yaml(text, path);
}

}  // namespace trajan::io
