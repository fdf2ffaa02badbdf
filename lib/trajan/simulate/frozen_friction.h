#pragma once

// The stiff part of a free plant's rate near rest, for the split periods of StiffnessGuardedRungeKutta: the joints'
// friction accelerating through the mass matrix frozen at a state y0 = (q0, qd0, s0),
//   phi(q, qd, s) = (qd, -M(q0)^-1 friction(qd), 0),   friction_i(qd) = viscous_i qd_i + coulomb_i coulomb_shape(qd_i).
// The positions' rate qd is in it too: it changes as fast as the velocities do. What is left of the rate,
// f - phi = (0, M(q)^-1 (tau - b(q, qd) - friction(qd)) + M(q0)^-1 friction(qd), s'), varies slowly while q stays
// near q0: its dependence on the velocities is the Coriolis term and (M(q)^-1 - M(q0)^-1) friction only.

#include <Eigen/Core>

#include "trajan/dynamics/rigid_body_model.h"
#include "trajan/simulate/stiffness_guarded_runge_kutta.h"

namespace trajan {

class FrozenFriction final : public StiffnessGuardedRungeKutta::StiffPart {
 public:
  explicit FrozenFriction(const RigidBodyModel& model);  // the model must outlive this
  void freeze(const Eigen::VectorXd& y) override;
  void rate(const Eigen::VectorXd& y, Eigen::VectorXd& ydot) const override;

 private:
  const RigidBodyModel& model_;
  Eigen::MatrixXd inverse_mass_;
};

}  // namespace trajan
