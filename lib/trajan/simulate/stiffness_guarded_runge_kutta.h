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
//
// Given the stiff part of the rate as a cheap term (StiffPart), a period the full step finds stiff is split instead
// (a multirate step): f(t, y) = s(t, y) + phi(y) exactly, phi being the stiff part frozen at the period's start and
// s = f - phi the rest, which varies slowly. s is evaluated at the period's two ends only (the end from a predictor
// pass) and taken linear in between (the trapezoidal rule's error, h^3 s'' / 12, for the slow part), while
// y' = s(t) + phi(y) is integrated by the guarded steps above, each evaluating phi only. With a stiff part a period
// is one full step or split (a full step is never shortened), and splitting goes on while the stiff part's rho
// stays above the bound at a full period.

#include <Eigen/Core>
#include <functional>
#include <string>

namespace trajan {

class StiffnessGuardedRungeKutta {
 public:
  // rate(t, y, ydot) writes dy/dt; it may throw (the exception passes through advance).
  using Rate = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot)>;

  // The stiff term of the rate, cheap to evaluate once frozen at a state.
  class StiffPart {
   public:
    virtual ~StiffPart() = default;
    virtual void freeze(const Eigen::VectorXd& y) = 0;
    virtual void rate(const Eigen::VectorXd& y, Eigen::VectorXd& ydot) const = 0;
  };

  // `longest_step` [s]: the period; `max_steps`: per call of advance (and per pass of a split period);
  // `stiffness_bound`: the largest h rho of an accepted step. At 0.125 RK4's amplification factor on a linear stiff
  // mode is within 3e-7 of exp(-0.125) (its stability ends at 2.79); what limits the accuracy is the friction's
  // slope rising within a step faster than rho shows. The tests of this file: a PUMA 560 held at 1 kHz stays within
  // 2e-10 rad of a 32-steps-per-period reference from rest to rest, 8e-9 rad where a joint reverses at speed (0.25
  // gives 2e-9 and 2.6e-8 rad). `stiff`, if given, must outlive the method.
  StiffnessGuardedRungeKutta(int size, double longest_step, long max_steps, StiffPart* stiff = nullptr,
                             double stiffness_bound = 0.125);

  // Advances y from t to target (> t). On success t = target; on failure (a rate not finite, more than max_steps
  // steps) y and t are those of the last accepted step and failure() says what happened and where.
  bool advance(const Rate& rate, double& t, double target, Eigen::Ref<Eigen::VectorXd> y);

  const std::string& failure() const { return failure_; }
  long steps() const { return full_.steps + split_periods_; }  // full steps and split periods
  long rate_evaluations() const { return full_.evaluations; }  // of `rate`
  long rejected_steps() const { return full_.rejected; }
  long split_periods() const { return split_periods_; }
  long stiff_part_evaluations() const { return stiff_count_.evaluations; }

 private:
  struct Count {
    long steps = 0, evaluations = 0, rejected = 0;
  };
  enum class Outcome { kReached, kFailed, kStiff };
  // The guarded steps of one rate over [t, target], their next length carried in `step`. With stop_when_stiff a
  // step that h rho rejects ends them (kStiff) instead of shortening.
  template <typename RateFunction>
  Outcome guarded_steps(const RateFunction& rate, double& t, double target, Eigen::Ref<Eigen::VectorXd> y,
                        double& step, double bound, bool stop_when_stiff, Count& count, double& largest_rho);
  bool split_period(const Rate& rate, double& t, double target, Eigen::Ref<Eigen::VectorXd> y);

  double longest_step_, stiffness_bound_;
  long max_steps_;
  StiffPart* stiff_;
  bool splitting_ = false;
  double step_;        // the next full step's length, carried over between calls
  double stiff_step_;  // the same for the steps of a split period
  Eigen::VectorXd k1_, k2_, k3_, k4_, start_, stage_, slow_start_, slow_slope_, fast_, predicted_;
  std::string failure_;
  Count full_, stiff_count_;
  long split_periods_ = 0;
};

}  // namespace trajan
