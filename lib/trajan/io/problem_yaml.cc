#include "trajan/io/problem_yaml.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "trajan/core/error.h"
#include "trajan/io/text_file.h"
#include "trajan/io/waypoint_csv.h"
#include "trajan/io/yaml_reader.h"

namespace trajan::io {
namespace {

constexpr double kDegree = M_PI / 180.0;

double sample_rate(const YamlReader& r, const YAML::Node& root) {
  if (!root["sample_rate"]) return 1000.0;
  const double rate = r.number(root["sample_rate"], "sample_rate");
  // An upper bound keeps a typo (1e30 Hz) from allocating the machine away: 1 MHz is past any servo loop.
  if (!(rate > 0.0) || !(rate <= 1e6)) {
    std::ostringstream m;
    m << rate << " Hz must lie in (0, 1e6]";
    r.fail(root["sample_rate"], "sample_rate", m.str());
  }
  return rate;
}

// The `optimise:` section (issue 3); every field optional.
OptimiseSpec parse_optimise(const YamlReader& r, const YAML::Node& node) {
  r.only_known_fields(node, "optimise", {"objective", "duration", "weights", "seed", "solver"});
  OptimiseSpec o;
  if (node["objective"]) {
    o.objective = r.text(node["objective"], "optimise.objective");
    if (o.objective != "min-time" && o.objective != "min-jerk" && o.objective != "time-jerk" &&
        o.objective != "path-min-time") {
      r.fail(node["objective"], "optimise.objective",
             "'" + o.objective + "' is not min-time, min-jerk, time-jerk or path-min-time");
    }
  }
  if (node["duration"]) {
    o.duration = r.finite(node["duration"], "optimise.duration");
    if (!(*o.duration > 0.0)) r.fail(node["duration"], "optimise.duration", "must be positive");
  }
  if (const YAML::Node w = node["weights"]) {
    r.only_known_fields(w, "optimise.weights", {"time", "jerk"});
    o.weight_time = r.number_or(w["time"], "optimise.weights.time", o.weight_time);
    o.weight_jerk = r.number_or(w["jerk"], "optimise.weights.jerk", o.weight_jerk);
    if (!(o.weight_time >= 0.0) || !std::isfinite(o.weight_time)) {
      r.fail(w["time"], "optimise.weights.time", "must be finite and non-negative");
    }
    if (!(o.weight_jerk >= 0.0) || !std::isfinite(o.weight_jerk)) {
      r.fail(w["jerk"], "optimise.weights.jerk", "must be finite and non-negative");
    }
  }
  if (node["seed"]) o.seed = r.text(node["seed"], "optimise.seed");
  if (node["solver"]) o.solver = r.text(node["solver"], "optimise.solver");
  return o;
}

// work_offsets: {G54: [x, y, z]}, tools: {1: {length: L}}, arc_tolerance: t, all in mm (G-code's own unit).
void parse_gcode_settings(const YamlReader& r, const YAML::Node& root, Problem& p) {
  constexpr double kMm = 1e-3;
  if (const YAML::Node offsets = root["work_offsets"]) {
    if (!offsets.IsMap()) r.fail(offsets, "work_offsets", "must be a mapping like {G54: [x, y, z]} (mm)");
    for (const auto& entry : offsets) {
      const std::string name = entry.first.as<std::string>();
      const std::string field = "work_offsets." + name;
      if (name.size() != 3 || name[0] != 'G' || name[1] != '5' || name[2] < '4' || name[2] > '9') {
        r.fail(entry.first, field, "is not a work offset G54..G59");
      }
      p.gcode_work_offsets[std::stoi(name.substr(1))] = kMm * r.vector(entry.second, field, 3, false);
    }
  }
  if (const YAML::Node tools = root["tools"]) {
    if (!tools.IsMap()) r.fail(tools, "tools", "must be a mapping like {1: {length: 120}} (mm)");
    for (const auto& entry : tools) {
      const std::string name = entry.first.as<std::string>(), field = "tools." + name;
      const bool number = !name.empty() && name.size() < 7 && name.find_first_not_of("0123456789") == std::string::npos;
      if (!number) r.fail(entry.first, field, "is not a tool number (the H of G43)");
      r.only_known_fields(entry.second, field, {"length"});
      if (!entry.second["length"]) r.fail(entry.second, field + ".length", "is missing (mm)");
      p.gcode_tool_lengths[std::stoi(name)] = kMm * r.finite(entry.second["length"], field + ".length");
    }
  }
  if (root["arc_tolerance"]) {
    p.gcode_arc_tolerance = kMm * r.finite(root["arc_tolerance"], "arc_tolerance");
    if (!(p.gcode_arc_tolerance > 0.0)) r.fail(root["arc_tolerance"], "arc_tolerance", "must be positive (mm)");
  }
}

Problem parse_joint_problem(const YamlReader& r, const YAML::Node& root) {
  // robot and simulate are read by simulation_setup when a simulation needs them.
  r.only_known_fields(root, "", {"name", "units", "limits", "waypoints", "profile", "sample_rate",
                                 "blend_acceleration", "blend", "robot", "simulate", "optimise", "waypoints_csv",
                                 "gcode", "work_offsets", "tools", "arc_tolerance"});
  Problem p;
  if (root["name"]) p.name = r.text(root["name"], "name");
  double scale = 1.0;
  if (root["units"]) {
    const std::string units = r.text(root["units"], "units");
    p.units = units;
    if (units == "deg") {
      scale = kDegree;
    } else if (units != "rad") {
      r.fail(root["units"], "units", "'" + units + "' is not rad or deg");
    }
  }
  if (root["gcode"]) p.gcode_program = r.file(root["gcode"], "gcode");
  if (root["robot"]) p.robot_file = r.file(root["robot"], "robot");
  if (!p.gcode_program.empty() && p.robot_file.empty()) {
    r.fail(root["gcode"], "gcode", "needs robot: the program's points are solved by its inverse kinematics");
  }
  parse_gcode_settings(r, root, p);
  const YAML::Node waypoints = root["waypoints"];
  int joints = -1;
  if (root["waypoints_csv"]) {
    if (waypoints) r.fail(root["waypoints_csv"], "waypoints_csv", "give waypoints or waypoints_csv, not both");
    const std::string csv = r.file(root["waypoints_csv"], "waypoints_csv");
    p.waypoints = waypoints_from_csv(load_csv(csv, "the waypoint CSV", kMaxDescriptionBytes), scale);
    joints = static_cast<int>(p.waypoints.front().q.size());
  } else if (!waypoints.IsSequence() || waypoints.size() < 2) {
    r.fail(waypoints.IsDefined() ? waypoints : root, "waypoints", "must be a list of at least two waypoints");
  }
  for (std::size_t k = 0; waypoints && k < waypoints.size(); ++k) {
    const YAML::Node w = waypoints[k];
    const std::string field = "waypoints[" + std::to_string(k) + "]";
    r.only_known_fields(w, field, {"q", "qd", "qdd", "t"});
    if (!w["q"]) r.fail(w, field + ".q", "is missing");
    if (joints < 0) {
      joints = static_cast<int>(r.vector(w["q"], field + ".q", -1).size());
      if (joints == 0) r.fail(w["q"], field + ".q", "is empty: a problem needs at least one joint");
    }
    Waypoint waypoint;
    waypoint.q = scale * r.vector(w["q"], field + ".q", joints);
    if (w["qd"]) waypoint.qd = scale * r.vector(w["qd"], field + ".qd", joints);
    if (w["qdd"]) waypoint.qdd = scale * r.vector(w["qdd"], field + ".qdd", joints);
    if (w["t"]) waypoint.t = r.finite(w["t"], field + ".t");
    p.waypoints.push_back(std::move(waypoint));
  }
  p.limits = JointLimits::unlimited(joints);
  if (root["limits"]) {
    const YAML::Node limits = root["limits"];
    r.only_known_fields(limits, "limits", {"velocity", "acceleration", "jerk"});
    if (limits["velocity"]) p.limits.velocity = scale * r.limit(limits["velocity"], "limits.velocity", joints);
    if (limits["acceleration"]) {
      p.limits.acceleration = scale * r.limit(limits["acceleration"], "limits.acceleration", joints);
    }
    if (limits["jerk"]) p.limits.jerk = scale * r.limit(limits["jerk"], "limits.jerk", joints);
  }
  if (root["blend_acceleration"]) {
    p.blend_acceleration = scale * r.limit(root["blend_acceleration"], "blend_acceleration", joints);
  }
  if (const YAML::Node blend = root["blend"]) {
    // duration [s] for lfpb / linear-quintic; radius or deviation (position units) for linear-circular.
    r.only_known_fields(blend, "blend", {"radius", "deviation", "duration"});
    if (blend.size() != 1) r.fail(blend, "blend", "give one of duration, radius or deviation");
    for (const auto& [key, field, unit_scale] : {std::tuple{"radius", &p.blend_radius, scale},
                                                 std::tuple{"deviation", &p.blend_deviation, scale},
                                                 std::tuple{"duration", &p.blend_duration, 1.0}}) {
      if (!blend[key]) continue;
      const double value = unit_scale * r.finite(blend[key], std::string("blend.") + key);
      if (!(value > 0.0)) r.fail(blend[key], std::string("blend.") + key, "must be positive");
      *field = value;
    }
  }
  if (root["profile"]) p.profile = r.text(root["profile"], "profile");
  p.sample_rate = sample_rate(r, root);
  if (root["optimise"]) p.optimise = parse_optimise(r, root["optimise"]);
  return p;
}

PoseProblem parse_pose_problem(const YamlReader& r, const YAML::Node& root) {
  r.only_known_fields(root, "", {"name", "poses", "profile", "sample_rate"});
  PoseProblem p;
  if (root["name"]) p.name = r.text(root["name"], "name");
  const YAML::Node poses = root["poses"];
  if (!poses.IsSequence() || poses.size() < 2) r.fail(poses, "poses", "must be a list of at least two poses");
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const YAML::Node pose = poses[k];
    const std::string field = "poses[" + std::to_string(k) + "]";
    r.only_known_fields(pose, field, {"t", "position", "quaternion", "axis"});
    for (const char* required : {"t", "position"}) {
      if (!pose[required]) r.fail(pose, field + "." + required, "is missing");
    }
    if (pose["quaternion"].IsDefined() == pose["axis"].IsDefined()) {
      r.fail(pose, field, "give quaternion (the orientation) or axis (the tool axis only, profile tool-axis)");
    }
    p.times.push_back(r.finite(pose["t"], field + ".t"));
    if (k > 0 && !(p.times[k] > p.times[k - 1])) {
      std::ostringstream m;
      m << p.times[k] << " must be later than the previous pose's " << p.times[k - 1];
      r.fail(pose["t"], field + ".t", m.str());
    }
    const Eigen::VectorXd xyz = r.vector(pose["position"], field + ".position", -1, false);
    if (xyz.size() != 3) r.fail(pose["position"], field + ".position", "must have 3 entries (x, y, z)");
    p.positions.emplace_back(xyz);
    if (pose["axis"]) {
      const Eigen::VectorXd axis = r.vector(pose["axis"], field + ".axis", -1, false);
      if (axis.size() != 3 || std::abs(axis.norm() - 1.0) > 1e-6) {
        std::ostringstream m;
        m << "must be a unit vector [x, y, z]; its norm is " << axis.norm();
        r.fail(pose["axis"], field + ".axis", m.str());
      }
      p.axes.emplace_back(axis.normalized());
      if (p.first_pose_without_quaternion < 0) p.first_pose_without_quaternion = static_cast<int>(k);
      continue;
    }
    const Eigen::VectorXd wxyz = r.vector(pose["quaternion"], field + ".quaternion", -1, false);
    if (wxyz.size() != 4 || std::abs(wxyz.norm() - 1.0) > 1e-6) {
      std::ostringstream m;
      m << "must be a unit quaternion [w, x, y, z]; its norm is " << wxyz.norm();
      r.fail(pose["quaternion"], field + ".quaternion", m.str());
    }
    p.rotations.push_back(Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).normalized().toRotationMatrix());
    p.axes.emplace_back(p.rotations.back().col(2));
  }
  if (p.first_pose_without_quaternion >= 0) p.rotations.clear();
  if (root["profile"]) {
    p.profile = r.text(root["profile"], "profile");
    try {
      check_pose_profile(p.profile, "");
    } catch (const InvalidInput& e) {
      r.fail(root["profile"], "profile", e.what());
    }
  }
  p.sample_rate = sample_rate(r, root);
  return p;
}

}  // namespace

const std::vector<PoseProfileInfo>& pose_profiles() {
  static const std::vector<PoseProfileInfo> profiles = {
      {"se3-cubic", "pose problems (poses:): position cubic spline, orientation SO(3) cubic R_k exp(r(t))"},
      {"se3-quintic", "pose problems (poses:): position quintic spline, orientation SO(3) cubic"},
      {"se3-screw", "pose problems (poses:): screw motion T_k exp(xi(t)^), xi cubic in canonical coordinates, the "
                    "body twist continuous through the via poses"},
      {"frenet", "pose problems (poses:): quintic position, orientation the path's Frenet frame [T N B]"},
      {"tool-axis", "pose problems (poses: with axis or quaternion): quintic position, the tool axis carried along the "
                    "sphere (SO(3) cubic through parallel-transported frames), the rotation about it free"},
  };
  return profiles;
}

void check_pose_profile(const std::string& name, const std::string& where) {
  std::string known;
  for (const PoseProfileInfo& p : pose_profiles()) {
    if (p.name == name) return;
    known += known.empty() ? p.name : std::string(", ") + p.name;
  }
  throw InvalidInput(where + "'" + name + "' is not a pose profile (" + known + ")");
}

ProblemFile parse_problem(const std::string& text, const std::string& source) {
  const YamlReader r(source);
  const YAML::Node root = r.load(text);
  if (!root.IsMap()) r.fail(root, "problem", "must be a YAML mapping with waypoints (or poses)");
  try {
    if (root["poses"]) return parse_pose_problem(r, root);
    Problem p = parse_joint_problem(r, root);
    try {
      p.validate();
    } catch (const InvalidInput& e) {
      throw InvalidInput(source + ": " + e.what());
    }
    return p;
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a scalar
    r.rethrow(e);
  }
}

ProblemFile load_problem(const std::string& path) {
  return parse_problem(read_text_file(path, "the problem file", kMaxDescriptionBytes), path);
}

}  // namespace trajan::io
