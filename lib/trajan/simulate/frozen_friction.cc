#include "trajan/simulate/frozen_friction.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cstddef>

#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"

namespace trajan {

FrozenFriction::FrozenFriction(const RigidBodyModel& model)
    : model_(model), inverse_mass_(model.num_joints(), model.num_joints()) {}

void FrozenFriction::freeze(const Eigen::VectorXd& y) {
  const int n = model_.num_joints();
  inverse_mass_ = mass_matrix(model_, y.head(n)).llt().solve(Eigen::MatrixXd::Identity(n, n));
}

void FrozenFriction::rate(const Eigen::VectorXd& y, Eigen::VectorXd& ydot) const {
  const int n = model_.num_joints();
  ydot.head(n) = y.segment(n, n);
  // -M0^-1 friction column by column: Eigen's general product costs more than the arithmetic at this size.
  double* acceleration = ydot.data() + n;
  std::fill(acceleration, acceleration + n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double f = joint_friction(model_, j, y[n + j]);
    const double* column = inverse_mass_.data() + static_cast<std::ptrdiff_t>(j) * n;
    for (int i = 0; i < n; ++i) acceleration[i] -= column[i] * f;
  }
  ydot.tail(y.size() - 2 * n).setZero();
}

}  // namespace trajan
