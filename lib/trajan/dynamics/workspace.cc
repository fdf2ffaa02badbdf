#include "trajan/dynamics/workspace.h"

#include <Eigen/LU>

#include "trajan/core/error.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/coriolis_matrix.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/robot/kinematics.h"

namespace trajan {

TaskState task_state(const Robot& robot, const TaskAxes& axes, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::Vector3d p = forward_kinematics(robot, q).translation();
  const Eigen::MatrixXd J6 = geometric_jacobian(robot, q), Jdot6 = geometric_jacobian_derivative(robot, q, qd);
  const int m = static_cast<int>(axes.size());
  TaskState s{Eigen::VectorXd(m), Eigen::VectorXd(m), Eigen::MatrixXd(m, q.size()), Eigen::MatrixXd(m, q.size())};
  for (int r = 0; r < m; ++r) {
    s.x[r] = p[axes[r]];
    s.J.row(r) = J6.row(axes[r]);
    s.Jdot.row(r) = Jdot6.row(axes[r]);
  }
  s.xd = s.J * qd;
  return s;
}

WorkspaceDynamics workspace_dynamics(const Robot& robot, const TaskAxes& axes, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& qd) {
  if (static_cast<int>(axes.size()) != robot.num_joints()) {
    throw InvalidInput("workspace dynamics needs as many task axes as joints (" + std::to_string(axes.size()) +
                       " axes, " + std::to_string(robot.num_joints()) + " joints)");
  }
  const TaskState s = task_state(robot, axes, q, qd);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(s.J);
  const Eigen::MatrixXd Jinv = lu.inverse();
  const Eigen::MatrixXd JinvT = Jinv.transpose();
  const RigidBodyModel model(robot);
  const Eigen::MatrixXd M = mass_matrix(model, q);
  const Eigen::MatrixXd dJinv = -Jinv * s.Jdot * Jinv;  // d/dt(J^-1) = -J^-1 Jdot J^-1
  return {JinvT * M * Jinv, JinvT * (coriolis_matrix(model, q, qd) * Jinv + M * dJinv),
          JinvT * gravity_torques(model, q)};
}

}  // namespace trajan
