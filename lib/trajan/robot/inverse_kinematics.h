#pragma once

// Inverse kinematics of the tool frame (issue 7): damped least squares (Levenberg-Marquardt) on the geometric
// Jacobian, joint limits enforced by projection, seeded by the previous solution so that a path stays on one
// branch; and the inverse Jacobian for via-point velocities, damped near singularities.

#include <Eigen/Geometry>
#include <string>

#include "trajan/core/termination.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct IkOptions {
  int max_iterations = 100;              // Levenberg-Marquardt steps
  double position_tolerance = 1e-12;     // [m] stop when |p_target - p| is below it ...
  double orientation_tolerance = 1e-12;  // [rad] ... and the rotation error angle is below this
  bool position_only = false;            // ignore the orientation (robots with fewer than 6 joints)
  // Five-axis tasks: only the direction of the tool's z axis is prescribed (the target's third column), the rotation
  // about it is free; the step then keeps that rotation as near the seed's as the other rows allow (minimum norm).
  bool axis_only = false;
  double initial_damping = 1e-6;         // mu of (J^T J + mu I) dq = J^T e at the first step, adapted after
  double max_step = 0.5;                 // [rad | m] largest change of a joint in one step
};

struct IkSummary {
  Termination termination = Termination::kFailure;
  std::string message;             // why it stopped, with the remaining error
  int iterations = 0;
  double position_error = 0.0;     // [m]
  double orientation_error = 0.0;  // [rad] angle of R_target R^T (axis_only: angle between the tool axes)
  double manipulability = 0.0;     // sqrt(det(J J^T)) of the task rows at the solution (0: singular)
};

struct IkResult {
  Eigen::VectorXd q;
  IkSummary summary;
};

// Throws InvalidInput when the seed has the wrong size. Never throws for an unreachable pose: the summary says how
// far it stayed.
IkResult inverse_kinematics(const Robot& robot, const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                            const IkOptions& options = {});

struct JointVelocity {
  Eigen::VectorXd qd;
  double smallest_singular_value = 0.0;  // of the task Jacobian
  bool damped = false;                   // near a singularity the pseudo-inverse was damped (the twist is missed)
};

// qd with J qd = twist (linear velocity of the tool origin and angular velocity, base frame; the first 3 rows only
// when position_only): the pseudo-inverse, damped by lambda^2 = (threshold^2 - sigma_min^2) when the smallest
// singular value is below `singular_threshold`.
JointVelocity inverse_jacobian(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& twist,
                               bool position_only = false, double singular_threshold = 1e-3);

}  // namespace trajan
