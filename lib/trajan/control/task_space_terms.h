#pragma once

// What the task-space force controllers share (internal): vectors restricted to the task axes, and the joint
// posture kept in the null space of the task (Khatib 1987's dynamically consistent null space) so that a robot with
// more joints than task axes does not drift.

#include <Eigen/Core>

#include "trajan/control/controller.h"
#include "trajan/dynamics/workspace.h"

namespace trajan::control {

// v's coordinates along the task axes.
Eigen::VectorXd on_axes(const Eigen::Vector3d& v, const TaskAxes& axes);

// (I - J^T Jbar^T) M (kp (q_d - q) + kv (qd_d - qd)) with Jbar = M^-1 J^T (J M^-1 J^T)^-1: a torque that moves the
// joints toward the desired posture and leaves the tool's acceleration unchanged (zero when J is square).
Eigen::VectorXd null_space_posture(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const DesiredState& d, double kp, double kv);

// Jbar = M^-1 J^T (J M^-1 J^T)^-1, the inertia-weighted right inverse of J (J Jbar = I).
Eigen::MatrixXd dynamically_consistent_inverse(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J);

}  // namespace trajan::control
