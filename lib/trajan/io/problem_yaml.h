#pragma once

// Problem YAML (DESIGN.md, "Problem YAML"): the joint-space problem, or a task-space one whose waypoints are poses.

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

#include "trajan/lie/se3_trajectory.h"
#include "trajan/profiles/problem.h"

namespace trajan::io {

// A task-space problem: poses (position [m] and orientation) at given times, interpolated on R^3 x SO(3).
struct PoseProblem {
  std::string name;
  std::vector<double> times;                 // [s]
  std::vector<Eigen::Vector3d> positions;    // [m]
  std::vector<Eigen::Vector3d> axes;         // the tool axis z of every pose (a quaternion's third column, or `axis`)
  std::vector<Eigen::Matrix3d> rotations;    // one per pose when every pose has a quaternion, else empty
  int first_pose_without_quaternion = -1;    // the first pose giving only `axis` (profile tool-axis), -1: none
  std::string profile = "se3-cubic";  // one of pose_profiles()
  double sample_rate = 1000.0;               // [Hz]
};

using ProblemFile = std::variant<Problem, PoseProblem>;

// The profiles a pose problem takes, with one line each for --list-profiles.
struct PoseProfileInfo {
  const char* name;
  const char* description;
};
const std::vector<PoseProfileInfo>& pose_profiles();
// Throws InvalidInput listing the pose profiles unless `name` is one; `where` prefixes the message.
void check_pose_profile(const std::string& name, const std::string& where);

// Parses YAML text; `source` names it in messages ("problem.yaml:4:11: limits.jerk[1] (joint 2) = -3: must be
// positive"). Degrees (units: deg) are converted to radians here, so everything downstream is SI. Unknown fields
// are errors, so that a typing slip is not silently ignored. Throws InvalidInput.
ProblemFile parse_problem(const std::string& text, const std::string& source);

// Reads and parses a file; a file that cannot be read is an InvalidInput naming it.
ProblemFile load_problem(const std::string& path);

}  // namespace trajan::io
