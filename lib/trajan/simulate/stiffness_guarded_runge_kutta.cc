#include "trajan/simulate/stiffness_guarded_runge_kutta.h"

#include <algorithm>
#include <sstream>

namespace trajan {

namespace {
// The predictor pass of a split period steps at this multiple of the bound: its error reaches the result only
// through the slow part's value at the period's end.
constexpr double kPredictorBoundFactor = 4.0;
}  // namespace

StiffnessGuardedRungeKutta::StiffnessGuardedRungeKutta(int size, double longest_step, long max_steps,
                                                       StiffPart* stiff, double stiffness_bound)
    : longest_step_(longest_step),
      stiffness_bound_(stiffness_bound),
      max_steps_(max_steps),
      stiff_(stiff),
      step_(longest_step),
      stiff_step_(longest_step),
      k1_(size), k2_(size), k3_(size), k4_(size), start_(size), stage_(size),
      slow_start_(size), slow_slope_(size), fast_(size), predicted_(size) {}

template <typename RateFunction>
StiffnessGuardedRungeKutta::Outcome StiffnessGuardedRungeKutta::guarded_steps(
    const RateFunction& rate, double& t, double target, Eigen::Ref<Eigen::VectorXd> y, double& step,
    double bound, bool stop_when_stiff, Count& count, double& largest_rho) {
  long steps_here = 0;
  while (t < target) {
    if (++steps_here > max_steps_) {
      std::ostringstream m;
      m << "rk4: more than max_steps = " << max_steps_ << " steps before t = " << target << " s (step " << step
        << " s at t = " << t << " s)";
      failure_ = m.str();
      return Outcome::kFailed;
    }
    // The last step of the interval lands on target exactly; one that would leave a sliver stretches over it.
    const double remaining = target - t;
    const bool landing = remaining <= step * (1.0 + 1e-9);
    const double h = landing ? remaining : step;
    start_ = y;
    rate(t, start_, k1_);
    stage_ = start_ + 0.5 * h * k1_;
    rate(t + 0.5 * h, stage_, k2_);
    stage_ = start_ + 0.5 * h * k2_;
    rate(t + 0.5 * h, stage_, k3_);
    stage_ = start_ + h * k3_;
    rate(t + h, stage_, k4_);
    count.evaluations += 4;
    if (!(k1_.allFinite() && k2_.allFinite() && k3_.allFinite() && k4_.allFinite())) {
      std::ostringstream m;
      m << "rk4: the right-hand side is not finite (NaN or inf) within [" << t << ", " << t + h << "] s";
      failure_ = m.str();
      return Outcome::kFailed;
    }
    // g3 - g2 = h/2 (k2 - k1).
    const double stage_gap = 0.5 * h * (k2_ - k1_).norm();
    const double rho = stage_gap > 0.0 ? (k3_ - k2_).norm() / stage_gap : 0.0;
    largest_rho = std::max(largest_rho, rho);
    const double fitting = rho > 0.0 ? 0.9 * bound / rho : longest_step_;
    if (h * rho > bound) {
      ++count.rejected;
      if (stop_when_stiff) return Outcome::kStiff;
      step = std::min(0.5 * h, fitting);
      continue;
    }
    y += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    t = landing ? target : t + h;
    ++count.steps;
    // A step shortened only to land on target does not shorten the next one. Where a stiff period is split, a full
    // step is never shortened.
    step = stop_when_stiff ? longest_step_ : std::min({longest_step_, 2.0 * step, fitting});
  }
  return Outcome::kReached;
}

bool StiffnessGuardedRungeKutta::advance(const Rate& rate, double& t, double target, Eigen::Ref<Eigen::VectorXd> y) {
  if (!splitting_) {
    double largest_rho = 0.0;
    const Outcome outcome =
        guarded_steps(rate, t, target, y, step_, stiffness_bound_, stiff_ != nullptr, full_, largest_rho);
    if (outcome != Outcome::kStiff) return outcome == Outcome::kReached;
    splitting_ = true;
  }
  return split_period(rate, t, target, y);
}

bool StiffnessGuardedRungeKutta::split_period(const Rate& rate, double& t, double target,
                                              Eigen::Ref<Eigen::VectorXd> y) {
  const double start = t, length = target - t;
  stiff_->freeze(y);
  // The slow part s = f - phi at the start, and its slope from its value at the predicted end.
  predicted_ = y;
  rate(start, predicted_, slow_start_);
  stiff_->rate(predicted_, fast_);
  slow_start_ -= fast_;
  slow_slope_.setZero();
  const auto split_rate = [this, start](double time, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    stiff_->rate(x, xdot);
    xdot += slow_start_ + (time - start) * slow_slope_;
  };
  double time = start, largest_rho = 0.0;
  double predictor_step = std::min(longest_step_, kPredictorBoundFactor * stiff_step_);
  if (guarded_steps(split_rate, time, target, predicted_, predictor_step, kPredictorBoundFactor * stiffness_bound_,
                    false, stiff_count_, largest_rho) != Outcome::kReached) {
    return false;
  }
  rate(target, predicted_, slow_slope_);
  stiff_->rate(predicted_, fast_);
  full_.evaluations += 2;
  stiff_count_.evaluations += 2;
  slow_slope_ = (slow_slope_ - fast_ - slow_start_) / length;
  // The corrector: s linear between its two ends.
  time = start;
  largest_rho = 0.0;
  const Outcome outcome =
      guarded_steps(split_rate, time, target, y, stiff_step_, stiffness_bound_, false, stiff_count_, largest_rho);
  t = time;
  if (outcome != Outcome::kReached) return false;
  ++split_periods_;
  // No longer stiff at a full period (step_ is the period still: with a stiff part full steps never shorten).
  if (longest_step_ * largest_rho <= stiffness_bound_) splitting_ = false;
  return true;
}

}  // namespace trajan
