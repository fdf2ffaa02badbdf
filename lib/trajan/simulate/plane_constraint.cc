#include "trajan/simulate/plane_constraint.h"

#include <Eigen/Cholesky>
#include <sstream>
#include <stdexcept>

#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/dynamics/workspace.h"

namespace trajan {

ConstrainedMotion plane_constrained_motion(const Robot& plant, const RigidBodyModel& dynamics,
                                           const Environment& plane, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& qd, const Eigen::VectorXd& tau0,
                                           const Eigen::VectorXd& tau_per_force) {
  const TaskState tool = task_state(plant, {0, 1, 2}, q, qd);
  const Eigen::RowVectorXd A = plane.normal.transpose() * tool.J;
  ConstrainedMotion m;
  m.drift = plane.signed_distance(tool.x);
  m.drift_rate = A * qd;
  const double alpha = plane.stabilisation;
  const double b = -plane.normal.dot(tool.Jdot * qd) - 2.0 * alpha * m.drift_rate - alpha * alpha * m.drift;
  const Eigen::LLT<Eigen::MatrixXd> M(mass_matrix(dynamics, q));
  const Eigen::VectorXd h = inverse_dynamics(dynamics, q, qd, Eigen::VectorXd::Zero(q.size()));
  const Eigen::VectorXd free_qdd = M.solve(tau0 - h);
  const Eigen::VectorXd qdd_per_force = M.solve(A.transpose() + tau_per_force);
  const double gain = A.dot(qdd_per_force);
  if (!(gain > 1e-12 * A.squaredNorm())) {
    std::ostringstream s;
    s << "the rigid plane cannot be held: A M^-1 (A^T + dtau/dlambda) = " << gain << " is not positive";
    throw std::runtime_error(s.str());
  }
  m.multiplier = (b - A.dot(free_qdd)) / gain;
  m.qdd = free_qdd + m.multiplier * qdd_per_force;
  return m;
}

}  // namespace trajan
