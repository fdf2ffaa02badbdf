#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/trajectory_csv.h"

namespace trajan::io {
namespace {

std::string number(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  return format_number(x);
}

// Only the limits that are given (finite): an absent limit reads back as none.
std::string limits(const Link& l) {
  std::ostringstream out;
  const char* separator = "";
  if (std::isfinite(l.position_min) && std::isfinite(l.position_max)) {
    out << "position: [" << number(l.position_min) << ", " << number(l.position_max) << "]";
    separator = ", ";
  }
  for (const auto& [name, value] : {std::pair{"velocity", l.velocity_limit}, std::pair{"acceleration", l.acceleration_limit},
                                    std::pair{"jerk", l.jerk_limit}, std::pair{"torque", l.torque_limit}}) {
    if (!std::isfinite(value)) continue;
    out << separator << name << ": " << number(value);
    separator = ", ";
  }
  return out.str();
}

}  // namespace

std::string robot_yaml(const Robot& robot) {
  std::ostringstream out;
  const bool modified = !robot.links.empty() && robot.links.front().dh && robot.links.front().dh->modified;
  out << "name: " << (robot.name.empty() ? "robot" : robot.name) << "\n";
  out << "gravity: [" << number(robot.gravity.x()) << ", " << number(robot.gravity.y()) << ", "
      << number(robot.gravity.z()) << "]\n";
  out << "convention: " << (modified ? "modified" : "standard") << "\n";
  out << "coulomb_smoothing: " << number(robot.coulomb_smoothing) << "\n";
  out << "joints:\n";
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const Link& l = robot.links[i];
    if (!l.dh || l.dh->modified != modified) {
      throw InvalidInput("link " + std::to_string(i + 1) + " of " + robot.name +
                         " has no DH parameters (a URDF robot): it cannot be written as robot YAML");
    }
    const Eigen::Matrix3d& I = l.inertia;
    out << "  - {type: " << (l.type == JointType::kRevolute ? "revolute" : "prismatic") << ", d: " << number(l.dh->d)
        << ", a: " << number(l.dh->a) << ", alpha: " << number(l.dh->alpha) << ", theta: " << number(l.dh->theta)
        << ", offset: " << number(l.offset) << ",\n     mass: " << number(l.mass) << ", com: [" << number(l.com.x())
        << ", " << number(l.com.y()) << ", " << number(l.com.z()) << "], inertia: [" << number(I(0, 0)) << ", "
        << number(I(1, 1)) << ", " << number(I(2, 2)) << ", " << number(I(0, 1)) << ", " << number(I(1, 2)) << ", "
        << number(I(0, 2)) << "],\n     friction: {viscous: " << number(l.viscous) << ", coulomb: "
        << number(l.coulomb) << "}, armature: " << number(l.armature) << ", torque_offset: " << number(l.torque_offset)
        << ",\n     limits: {" << limits(l) << "}}\n";
  }
  if (!robot.tool.isApprox(Eigen::Isometry3d::Identity(), 0.0)) {
    const Eigen::Quaterniond q(robot.tool.linear());
    const Eigen::Vector3d p = robot.tool.translation();
    out << "tool: {position: [" << number(p.x()) << ", " << number(p.y()) << ", " << number(p.z())
        << "], quaternion: [" << number(q.w()) << ", " << number(q.x()) << ", " << number(q.y()) << ", "
        << number(q.z()) << "]}\n";
  }
  return out.str();
}

}  // namespace trajan::io
