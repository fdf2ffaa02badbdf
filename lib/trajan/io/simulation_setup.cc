#include "trajan/io/simulation_setup.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/yaml_reader.h"

namespace trajan::io {
namespace {

YAML::Node load_root(const std::string& problem_path) {
  try {
    return YAML::LoadFile(problem_path);
  } catch (const YAML::BadFile&) {
    throw InvalidInput(problem_path + ": cannot open the problem file");
  } catch (const YAML::Exception& e) {
    std::ostringstream m;
    m << problem_path << ":" << e.mark.line + 1 << ":" << e.mark.column + 1 << ": not valid YAML: " << e.msg;
    throw InvalidInput(m.str());
  }
}

Environment parse_environment(const YamlReader& r, const YAML::Node& node) {
  const std::string at = "simulate.environment";
  if (!node.IsMap()) r.fail(node, at, "must be a mapping");
  r.only_known_fields(node, at, {"type", "point", "normal", "stiffness", "damping", "friction", "friction_smoothing",
                                 "stabilisation", "desired_force", "force_ramp"});
  Environment e;
  if (!node["type"]) r.fail(node, at + ".type", "is missing (compliant-plane or rigid-plane)");
  const std::string type = r.text(node["type"], at + ".type");
  if (type == "compliant-plane") {
    e.type = Environment::Type::kCompliantPlane;
  } else if (type == "rigid-plane") {
    e.type = Environment::Type::kRigidPlane;
  } else {
    r.fail(node["type"], at + ".type", "'" + type + "' is not compliant-plane or rigid-plane");
  }
  if (node["point"]) e.point = r.vector(node["point"], at + ".point", 3, false);
  if (node["normal"]) {
    const Eigen::Vector3d normal = r.vector(node["normal"], at + ".normal", 3, false);
    if (!(normal.norm() > 0.0)) r.fail(node["normal"], at + ".normal", "must not be zero");
    e.normal = normal.normalized();  // a direction: any length names it
  }
  const bool compliant = e.type == Environment::Type::kCompliantPlane;
  for (const char* field : {"stiffness", "damping", "friction", "friction_smoothing"}) {
    if (node[field] && !compliant) r.fail(node[field], at + "." + field, "applies to a compliant-plane only");
  }
  if (node["stabilisation"] && compliant)
    r.fail(node["stabilisation"], at + ".stabilisation", "applies to a rigid-plane only");
  if (compliant && !node["stiffness"]) r.fail(node, at + ".stiffness", "is missing (N/m)");
  e.stiffness = r.number_or(node["stiffness"], at + ".stiffness", e.stiffness);
  e.damping = r.number_or(node["damping"], at + ".damping", e.damping);
  e.friction = r.number_or(node["friction"], at + ".friction", e.friction);
  e.friction_smoothing = r.number_or(node["friction_smoothing"], at + ".friction_smoothing", e.friction_smoothing);
  e.stabilisation = r.number_or(node["stabilisation"], at + ".stabilisation", e.stabilisation);
  e.desired_force = r.number_or(node["desired_force"], at + ".desired_force", e.desired_force);
  e.force_ramp = r.number_or(node["force_ramp"], at + ".force_ramp", e.force_ramp);
  try {
    e.validate();
  } catch (const InvalidInput& error) {
    r.fail(node, at, error.what());
  }
  return e;
}

SimulationSetup parse_setup(const std::string& problem_path, const std::string& robot_override) {
  const YamlReader r(problem_path);
  const YAML::Node root = load_root(problem_path);
  SimulationSetup s;
  if (!robot_override.empty()) {
    s.plant = load_robot(robot_override);
  } else if (root["robot"]) {
    s.plant = load_robot(r.file(root["robot"], "robot"));
  } else {
    throw InvalidInput(problem_path + ": robot: is missing (give the robot file in the problem or with --robot)");
  }
  const int n = s.plant.num_joints();
  const double unit = root["units"] && root["units"].as<std::string>() == "deg" ? M_PI / 180.0 : 1.0;
  s.model = s.plant;
  s.controller.kp = Eigen::VectorXd::Constant(n, 100.0);
  s.controller.kv = Eigen::VectorXd::Constant(n, 20.0);
  const YAML::Node sim = root["simulate"];
  if (!sim) return s;
  s.has_simulate_section = true;
  if (!sim.IsMap()) r.fail(sim, "simulate", "must be a mapping");
  const std::set<std::string> known = {"controller", "kp", "kv", "task_axes", "adaptation_gain", "model_error", "model",
                                       "control_rate", "saturate", "method", "rtol", "atol", "initial_q",
                                       "initial_qd", "max_wall_time", "environment", "kf", "ki", "mass",
                                       "posture_kp", "posture_kv"};
  for (const auto& entry : sim) {
    if (!known.count(entry.first.as<std::string>())) {
      r.fail(entry.first, "simulate." + entry.first.as<std::string>(), "unknown field");
    }
  }
  if (sim["controller"]) s.controller.type = sim["controller"].as<std::string>();
  if (sim["task_axes"]) {
    s.controller.task_axes.clear();
    for (std::size_t k = 0; k < sim["task_axes"].size(); ++k) {
      const std::string axis = sim["task_axes"][k].as<std::string>();
      if (axis != "x" && axis != "y" && axis != "z") {
        r.fail(sim["task_axes"][k], "simulate.task_axes[" + std::to_string(k) + "]", "'" + axis + "' is not x, y or z");
      }
      s.controller.task_axes.push_back(axis[0] - 'x');
    }
  }
  const int gains = uses_task_axes(s.controller.type) ? static_cast<int>(s.controller.task_axes.size()) : n;
  s.controller.kp = sim["kp"] ? r.per_joint(sim["kp"], "simulate.kp", gains) : Eigen::VectorXd::Constant(gains, 100.0);
  s.controller.kv = sim["kv"] ? r.per_joint(sim["kv"], "simulate.kv", gains) : Eigen::VectorXd::Constant(gains, 20.0);
  if (sim["adaptation_gain"]) s.controller.adaptation_gain = r.finite(sim["adaptation_gain"], "simulate.adaptation_gain");
  ControllerSettings& c = s.controller;
  c.force_gain = r.number_or(sim["kf"], "simulate.kf", c.force_gain);
  c.force_integral_gain = r.number_or(sim["ki"], "simulate.ki", c.force_integral_gain);
  c.posture_kp = r.number_or(sim["posture_kp"], "simulate.posture_kp", c.posture_kp);
  c.posture_kv = r.number_or(sim["posture_kv"], "simulate.posture_kv", c.posture_kv);
  const int axes = static_cast<int>(c.task_axes.size());
  c.impedance_mass = sim["mass"] ? r.per_joint(sim["mass"], "simulate.mass", axes) : Eigen::VectorXd::Constant(axes, 1.0);
  if (sim["environment"]) {
    s.options.environment = parse_environment(r, sim["environment"]);
    c.surface_normal = s.options.environment.normal;
  }
  if (is_force_controller(c.type) && !s.options.environment.present()) {
    r.fail(sim["controller"], "simulate.controller", "'" + c.type + "' presses on a surface: give simulate.environment");
  }
  if (sim["model_error"] && sim["model"]) r.fail(sim["model"], "simulate.model", "give model or model_error, not both");
  if (sim["model"]) {
    s.model = load_robot(r.file(sim["model"], "simulate.model"));
    if (s.model.num_joints() != n) r.fail(sim["model"], "simulate.model", "has a different number of joints");
  }
  if (sim["model_error"]) {
    const double e = r.finite(sim["model_error"], "simulate.model_error");
    if (!(e > -1.0)) r.fail(sim["model_error"], "simulate.model_error", "must be greater than -1");
    Eigen::VectorXd pi = parameter_vector(s.plant);
    for (int i = 0; i < n; ++i) pi.segment<10>(kParametersPerLink * i) *= 1.0 + e;
    s.model = with_parameters(s.plant, pi);
  }
  SimulationOptions& o = s.options;
  if (sim["control_rate"]) o.control_rate = r.finite(sim["control_rate"], "simulate.control_rate");
  if (sim["saturate"]) o.saturate_torque = sim["saturate"].as<bool>();
  if (sim["method"]) {
    const std::string method = sim["method"].as<std::string>();
    using Method = SimulationOptions::Method;
    if (method == "auto") {
      o.method = Method::kAutomatic;
    } else if (method == "bdf") {
      o.method = Method::kBdf;
    } else if (method == "adams") {
      o.method = Method::kAdams;
    } else if (method == "rk4") {
      o.method = Method::kRungeKutta4;
    } else {
      r.fail(sim["method"], "simulate.method", "'" + method + "' is not auto, bdf, adams or rk4");
    }
  }
  if (sim["rtol"]) o.relative_tolerance = r.finite(sim["rtol"], "simulate.rtol");
  if (sim["atol"]) o.absolute_tolerance = r.finite(sim["atol"], "simulate.atol");
  if (sim["max_wall_time"]) o.max_wall_time = r.finite(sim["max_wall_time"], "simulate.max_wall_time");
  if (sim["initial_q"]) o.initial_q = unit * r.per_joint(sim["initial_q"], "simulate.initial_q", n);
  if (sim["initial_qd"]) o.initial_qd = unit * r.per_joint(sim["initial_qd"], "simulate.initial_qd", n);
  try {
    o.validate(n);
  } catch (const InvalidInput& e) {
    throw InvalidInput(problem_path + ": " + e.what());
  }
  return s;
}

}  // namespace

SimulationSetup load_simulation_setup(const std::string& problem_path, const std::string& robot_override) {
  try {
    return parse_setup(problem_path, robot_override);
  } catch (const YAML::Exception& e) {  // a value of the wrong kind (a list where a name was expected, ...)
    YamlReader(problem_path).rethrow(e);
  }
}

bool problem_names_robot(const std::string& problem_path) {
  const YAML::Node root = load_root(problem_path);
  return root.IsMap() && root["robot"].IsDefined();
}

}  // namespace trajan::io
