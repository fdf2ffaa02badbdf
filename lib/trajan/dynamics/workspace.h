#pragma once

// The notes' workspace dynamics: with x = f(q) the tool position along chosen base axes and xdot = J qd (J square
// and invertible), Mt = J^-T M J^-1, Ct = J^-T (C J^-1 + M d/dt(J^-1)), Nt = J^-T N, so that
// Mt xddot + Ct xdot + Nt = J^-T tau.

#include <Eigen/Core>
#include <vector>

#include "trajan/robot/robot_model.h"

namespace trajan {

// Which coordinates of the tool position form x (0 = x, 1 = y, 2 = z).
using TaskAxes = std::vector<int>;

struct TaskState {
  Eigen::VectorXd x, xd;          // [m], [m/s]
  Eigen::MatrixXd J, Jdot;        // dx/dq and its time derivative along qd
};
TaskState task_state(const Robot& robot, const TaskAxes& axes, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

struct WorkspaceDynamics {
  Eigen::MatrixXd M, C;  // Mt, Ct
  Eigen::VectorXd N;     // Nt
};
// Throws InvalidInput unless there are as many task axes as joints; the caller checks the conditioning of J.
WorkspaceDynamics workspace_dynamics(const Robot& robot, const TaskAxes& axes, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd);

}  // namespace trajan
