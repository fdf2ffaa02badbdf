#include "trajan/path/cartesian_path.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/path/joint_path.h"
#include "trajan/profiles/hermite_spline.h"
#include "trajan/robot/inverse_kinematics.h"
#include "trajan/robot/kinematics.h"

namespace trajan {

CartesianPath cartesian_path(const Robot& robot, const std::vector<Eigen::Vector3d>& points,
                             const Eigen::Matrix3d& rotation, double tool_length, const Eigen::VectorXd& seed,
                             double spacing, const PathEnds* ends) {
  if (robot.num_joints() != 6) {
    throw InvalidInput("a task-space path needs a six-joint robot; " + robot.name + " has " +
                       std::to_string(robot.num_joints()));
  }
  if (!(spacing > 0.0)) throw InvalidInput("the path's IK spacing must be positive");
  std::vector<Eigen::VectorXd> tips(points.begin(), points.end());
  const PiecewisePolynomial tool = joint_path(tips, ends);
  // The tool frame (the spindle nose) runs parallel to the tip, tool_length back along its z axis.
  const Eigen::Vector3d nose_offset = -tool_length * rotation.col(2);
  std::vector<double> sigma;
  for (int k = 0; k < tool.num_segments(); ++k) {
    const double from = tool.breaks()[k], to = tool.breaks()[k + 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil((to - from) / spacing)));
    for (int j = 0; j < pieces; ++j) sigma.push_back(from + (to - from) * j / pieces);
  }
  sigma.push_back(tool.end_time());
  std::vector<Eigen::VectorXd> q, dq, ddq;
  Eigen::VectorXd previous = seed;
  IkOptions ik;
  for (double s : sigma) {
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = rotation;
    target.translation() = tool.value(s) + nose_offset;
    const IkResult solved = inverse_kinematics(robot, target, previous, ik);
    if (!(solved.summary.position_error <= 1e-9) || !(solved.summary.orientation_error <= 1e-9)) {
      std::ostringstream m;
      m << "the tool path is not reached by robot " << robot.name << " at (" << target.translation().transpose()
        << ") m: " << solved.summary.message;
      throw InvalidInput(m.str());
    }
    previous = solved.q;
    const Eigen::MatrixXd J = geometric_jacobian(robot, solved.q);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
    if (!(std::abs(J.determinant()) > 1e-12)) {
      std::ostringstream m;
      m << "the tool path passes a singularity of robot " << robot.name << " at (" << target.translation().transpose()
        << ") m";
      throw InvalidInput(m.str());
    }
    Eigen::VectorXd twist = Eigen::VectorXd::Zero(6), twist_rate = Eigen::VectorXd::Zero(6);
    twist.head<3>() = tool.derivative(s, 1);
    twist_rate.head<3>() = tool.derivative(s, 2);
    const Eigen::VectorXd v = lu.solve(twist);
    q.push_back(solved.q);
    dq.push_back(v);
    ddq.push_back(lu.solve(twist_rate - geometric_jacobian_derivative(robot, solved.q, v) * v));
  }
  return {tool, hermite_segments(2, sigma, q, dq, ddq)};
}

}  // namespace trajan
