#pragma once

// The classic fourth-order Runge-Kutta method (Hairer, Norsett & Wanner, Solving ODEs I, §II.1) for the closed loop
// between two instants of a zero-order hold. There the torque is constant and the motion smooth, and a one-step
// method needs no restart when the torque steps at the next instant (a multistep method's history does).
//
// A step is as long as the period allows while h rho stays within the bound, rho = |k3 - k2| / |g3 - g2| being the
// stages' own estimate of the Jacobian's dominant eigenvalue (the estimate DOPRI5 uses for its stiffness detection,
// Hairer & Wanner, Solving ODEs II, §IV.2; here g2 = y + h/2 k1, g3 = y + h/2 k2), which costs no evaluation. Near
// rest the smoothed Coulomb friction makes the plant stiff (slope coulomb / smoothing at qd = 0) and a held torque
// excites that mode at every period: the step shrinks there and grows back, at most doubling per step, its length
// carried over from one period to the next. A stiff mode that nothing excites shows in rho once it has grown to
// about rho^-2 of the state's other rates, and the step shrinks then.

#include <Eigen/Core>
#include <functional>
#include <string>

namespace trajan {

class StiffnessGuardedRungeKutta {
 public:
  // rate(t, y, ydot) writes dy/dt; it may throw (the exception passes through advance).
  using Rate = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot)>;

  // `longest_step` [s]: the period; `max_steps`: per call of advance; `stiffness_bound`: the largest h rho of an
  // accepted step. At 0.25 RK4's amplification factor on the stiff mode is within 1e-5 of exp(-0.25) (its
  // stability ends at 2.79), and a PUMA 560 held at 1 kHz stays within 2e-9 rad of a 32-steps-per-period reference
  // (the test of this file); 0.5 gives 2e-8 rad, 1 gives 2e-7 rad.
  StiffnessGuardedRungeKutta(int size, double longest_step, long max_steps, double stiffness_bound = 0.25);

  // Advances y from t to target (> t). On success t = target; on failure (a rate not finite, more than max_steps
  // steps) y and t are those of the last accepted step and failure() says what happened and where.
  bool advance(const Rate& rate, double& t, double target, Eigen::Ref<Eigen::VectorXd> y);

  const std::string& failure() const { return failure_; }
  long steps() const { return steps_; }
  long rate_evaluations() const { return rate_evaluations_; }
  long rejected_steps() const { return rejected_steps_; }

 private:
  double longest_step_, stiffness_bound_;
  long max_steps_;
  double step_;  // the next step's length, carried over between calls
  Eigen::VectorXd k1_, k2_, k3_, k4_, start_, stage_;
  std::string failure_;
  long steps_ = 0, rate_evaluations_ = 0, rejected_steps_ = 0;
};

}  // namespace trajan
