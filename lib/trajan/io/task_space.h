#pragma once

// Task-space via points to joint space (issue 7): each pose solved by inverse kinematics seeded by the previous
// solution (so a path stays on one branch), and the tool-point speed of a joint trajectory checked against the
// Cartesian feed rates it came with.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/io/gcode.h"
#include "trajan/robot/inverse_kinematics.h"

namespace trajan::io {

struct JointWaypoints {
  std::vector<Eigen::VectorXd> q;  // one per pose
  std::vector<IkSummary> ik;       // residuals per pose
};

// IK of each pose in turn, the first seeded by `seed`. `names[k]` names pose k in messages ("prog.nc:12").
// Robots with fewer than 6 joints solve for the position only. Throws InvalidInput naming the pose and the reason
// (distance to the target, manipulability) when one is not reached.
// With axis_only, only each pose's tool z axis is prescribed (five-axis tasks).
JointWaypoints solve_poses(const Robot& robot, const std::vector<Eigen::Isometry3d>& poses,
                           const std::vector<std::string>& names, const Eigen::VectorXd& seed, bool axis_only = false);

// The G-code points as poses; where the program gives no A B C, the tool keeps `default_rotation`.
std::vector<Eigen::Isometry3d> gcode_poses(const std::vector<GcodePoint>& points,
                                           const Eigen::Matrix3d& default_rotation);

// Per G-code move k (from point k to k + 1), the peak tool-point speed |J_v qd| and acceleration
// |J_v qdd + Jdot_v qd| of the joint trajectory over the time it takes (sampled at `rate`), given the times at which
// it passes the points.
struct ToolPeaks {
  double speed = 0.0;         // [m/s]
  double acceleration = 0.0;  // [m/s^2]
};
std::vector<ToolPeaks> peak_tool_motion(const Robot& robot, const PiecewisePolynomial& trajectory,
                                        const std::vector<double>& point_times, double rate);

}  // namespace trajan::io
