#pragma once

#include <Eigen/Core>
#include <string>

namespace trajan {

// Per-joint kinematic limits, |qd_i| <= velocity[i], |qdd_i| <= acceleration[i], |qddd_i| <= jerk[i]
// (the notes' constraints 1-3). A limit that is not given is +infinity.
struct JointLimits {
  Eigen::VectorXd velocity;      // [rad/s | m/s]
  Eigen::VectorXd acceleration;  // [rad/s^2 | m/s^2]
  Eigen::VectorXd jerk;          // [rad/s^3 | m/s^3]

  static JointLimits unlimited(int num_joints);
  int num_joints() const { return static_cast<int>(velocity.size()); }
  // Throws InvalidInput naming the quantity, joint and value unless every limit is positive (infinity allowed) and
  // all three vectors have num_joints entries.
  void validate(int num_joints) const;
};

// The message for a limit or other per-joint quantity that is not positive, e.g.
// "jerk limit -3 of joint 2 must be positive" (joints numbered from 1).
std::string not_positive_message(const std::string& quantity, int joint_index, double value);

}  // namespace trajan
