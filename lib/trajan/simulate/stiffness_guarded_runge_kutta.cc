#include "trajan/simulate/stiffness_guarded_runge_kutta.h"

#include <algorithm>
#include <sstream>

namespace trajan {

StiffnessGuardedRungeKutta::StiffnessGuardedRungeKutta(int size, double longest_step, long max_steps,
                                                       double stiffness_bound)
    : longest_step_(longest_step),
      stiffness_bound_(stiffness_bound),
      max_steps_(max_steps),
      step_(longest_step),
      k1_(size), k2_(size), k3_(size), k4_(size), start_(size), stage_(size) {}

bool StiffnessGuardedRungeKutta::advance(const Rate& rate, double& t, double target, Eigen::Ref<Eigen::VectorXd> y) {
  long steps_here = 0;
  while (t < target) {
    if (++steps_here > max_steps_) {
      std::ostringstream m;
      m << "rk4: more than max_steps = " << max_steps_ << " steps before t = " << target << " s (step " << step_
        << " s at t = " << t << " s)";
      failure_ = m.str();
      return false;
    }
    // The last step of the interval lands on target exactly; one that would leave a sliver stretches over it.
    const double remaining = target - t;
    const bool landing = remaining <= step_ * (1.0 + 1e-9);
    const double h = landing ? remaining : step_;
    start_ = y;
    rate(t, start_, k1_);
    stage_ = start_ + 0.5 * h * k1_;
    rate(t + 0.5 * h, stage_, k2_);
    stage_ = start_ + 0.5 * h * k2_;
    rate(t + 0.5 * h, stage_, k3_);
    stage_ = start_ + h * k3_;
    rate(t + h, stage_, k4_);
    rate_evaluations_ += 4;
    if (!(k1_.allFinite() && k2_.allFinite() && k3_.allFinite() && k4_.allFinite())) {
      std::ostringstream m;
      m << "rk4: the right-hand side is not finite (NaN or inf) within [" << t << ", " << t + h << "] s";
      failure_ = m.str();
      return false;
    }
    // g3 - g2 = h/2 (k2 - k1).
    const double stage_gap = 0.5 * h * (k2_ - k1_).norm();
    const double rho = stage_gap > 0.0 ? (k3_ - k2_).norm() / stage_gap : 0.0;
    const double fitting = rho > 0.0 ? 0.9 * stiffness_bound_ / rho : longest_step_;
    if (h * rho > stiffness_bound_) {
      ++rejected_steps_;
      step_ = std::min(0.5 * h, fitting);
      continue;
    }
    y += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    t = landing ? target : t + h;
    ++steps_;
    // A step shortened only to land on target does not shorten the next one.
    step_ = std::min({longest_step_, 2.0 * step_, fitting});
  }
  return true;
}

}  // namespace trajan
