#include "trajan/control/task_space_terms.h"

#include <Eigen/Cholesky>

namespace trajan::control {

Eigen::VectorXd on_axes(const Eigen::Vector3d& v, const TaskAxes& axes) {
  Eigen::VectorXd x(axes.size());
  for (std::size_t r = 0; r < axes.size(); ++r) x[r] = v[axes[r]];
  return x;
}

Eigen::MatrixXd dynamically_consistent_inverse(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J) {
  const Eigen::MatrixXd Minv_Jt = M.llt().solve(J.transpose());
  return Minv_Jt * (J * Minv_Jt).ldlt().solve(Eigen::MatrixXd::Identity(J.rows(), J.rows()));
}

Eigen::VectorXd null_space_posture(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& qd, const DesiredState& d, double kp, double kv) {
  if (J.rows() >= J.cols()) return Eigen::VectorXd::Zero(q.size());
  const Eigen::VectorXd posture = M * (kp * (d.q - q) + kv * (d.qd - qd));
  return posture - J.transpose() * (dynamically_consistent_inverse(M, J).transpose() * posture);
}

}  // namespace trajan::control
