#include "trajan/io/task_space.h"

#include <algorithm>
#include <cmath>

#include <sstream>

#include "trajan/core/error.h"
#include "trajan/robot/kinematics.h"

namespace trajan::io {

JointWaypoints solve_poses(const Robot& robot, const std::vector<Eigen::Isometry3d>& poses,
                           const std::vector<std::string>& names, const Eigen::VectorXd& seed, bool axis_only) {
  IkOptions options;
  options.position_only = robot.num_joints() < 5 || (robot.num_joints() < 6 && !axis_only);
  options.axis_only = axis_only;
  options.position_tolerance = options.orientation_tolerance = 1e-10;
  JointWaypoints w;
  Eigen::VectorXd previous = seed;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const IkResult r = inverse_kinematics(robot, poses[k], previous, options);
    if (r.summary.termination != Termination::kSuccess) {
      std::ostringstream m;
      m << names[k] << ": via point " << k << " at (" << poses[k].translation().transpose()
        << ") m is not reached by robot " << robot.name << ": " << r.summary.message;
      throw InvalidInput(m.str());
    }
    w.q.push_back(r.q);
    w.ik.push_back(r.summary);
    previous = r.q;
  }
  return w;
}

std::vector<Eigen::Isometry3d> gcode_poses(const std::vector<GcodePoint>& points,
                                           const Eigen::Matrix3d& default_rotation) {
  std::vector<Eigen::Isometry3d> poses;
  for (const GcodePoint& p : points) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = p.oriented ? p.rotation() : default_rotation;
    // The programmed point is the tool tip; with a tool length (G43) the tool frame, the spindle nose, stays that
    // far back along its z axis.
    pose.translation() = p.position - p.tool_length * pose.linear().col(2);
    poses.push_back(pose);
  }
  return poses;
}

std::vector<ToolPeaks> peak_tool_motion(const Robot& robot, const PiecewisePolynomial& trajectory,
                                        const std::vector<double>& point_times, double rate) {
  std::vector<ToolPeaks> peaks;
  for (std::size_t k = 0; k + 1 < point_times.size(); ++k) {
    ToolPeaks peak;
    const double t0 = point_times[k], t1 = point_times[k + 1];
    // At the sample rate, within [2, 1e6] per move (the double is clamped before it becomes an int).
    const int steps = static_cast<int>(std::clamp(std::ceil((t1 - t0) * rate), 2.0, 1e6));
    for (int s = 0; s <= steps; ++s) {
      const double t = t0 + (t1 - t0) * s / steps;
      const Eigen::VectorXd q = trajectory.value(t), qd = trajectory.derivative(t, 1), qdd = trajectory.derivative(t, 2);
      const Eigen::MatrixXd J = geometric_jacobian(robot, q);
      peak.speed = std::max(peak.speed, (J.topRows(3) * qd).norm());
      const Eigen::Vector3d a = J.topRows(3) * qdd + geometric_jacobian_derivative(robot, q, qd).topRows(3) * qd;
      peak.acceleration = std::max(peak.acceleration, a.norm());
    }
    peaks.push_back(peak);
  }
  return peaks;
}

}  // namespace trajan::io
