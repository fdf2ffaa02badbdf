#pragma once

// The one-joint building block of the minimum-time transcription: a jerk-limited move of displacement h from a
// state (v0, a0) to a state (v1, a1) under |v| <= V, |a| <= A, |j| <= J, made of at most seven constant-jerk phases
// in three parts:
//
//   velocity change (v0, a0) -> (vc, 0)  |  cruise at vc for tc  |  velocity change (vc, 0) -> (v1, a1)
//
// Each velocity change is the fastest one (a trapezoid or triangle of acceleration at full jerk, B&M 2008 §3.4), so
// the move is fixed by the cruise velocity vc and the cruise time tc. Jerk-limited time optima are bang-bang in jerk
// with the velocity extremum at zero acceleration, which is this structure; it reproduces the closed-form double-S
// from rest to rest and finds the time optimum where the book's algorithm does not (B&M Ex 3.11: 1.7804 s instead
// of 1.9384 s). Every limit holds by construction, on the continuous trajectory: |j| = J in the ramps, |a| <= A at
// the pulse peaks, and the velocity is monotone within each part except where a boundary acceleration points away
// from vc, where it peaks at v + a|a| / (2J) (checked by `velocity_overshoot`).
//
// The functions are templates on the scalar so that ceres::Jet gives their exact derivatives to the NLP.

#include <array>
#include <cmath>
#include <optional>

#include <ceres/jet.h>

namespace trajan::optimise {

struct JointBounds {
  double velocity = 0.0;      // V > 0 [/s]
  double acceleration = 0.0;  // A > 0 [/s^2]
  double jerk = 0.0;          // J > 0 [/s^3]
};

template <typename S>
struct ConstantJerkPhase {
  S duration{};  // [s]
  S jerk{};      // [/s^3]
};

inline double value_of(double x) { return x; }
template <typename T, int N>
double value_of(const ceres::Jet<T, N>& x) {
  return x.a;
}

// sqrt with a zero derivative at zero: a velocity change that vanishes has duration 0, and its one-sided derivative
// (infinite) would poison the NLP's Jacobian with NaN.
template <typename S>
S guarded_sqrt(const S& x) {
  using std::sqrt;
  return value_of(x) > 0.0 ? S(sqrt(x)) : S(0.0);
}

// The fastest change from (v, a) to (target, 0): ramp the acceleration to the pulse peak s * alpha at jerk s * J,
// hold it, ramp it back to zero. s = +1 when the target lies above the velocity reached by ramping a straight to
// zero, v + a|a| / (2J); the peak is alpha^2 = J s (target - v) + a^2 / 2, capped at A with a hold that covers the
// rest. Requires |a| <= A.
template <typename S>
struct VelocityChange {
  std::array<ConstantJerkPhase<S>, 3> phases{};
  S duration{};      // [s]
  S displacement{};  // [rad | m], integral of the velocity over the change
};

template <typename S>
VelocityChange<S> velocity_change(const S& v, const S& a, const S& target, const JointBounds& bounds) {
  using std::abs;
  const double J = bounds.jerk, A = bounds.acceleration;
  const S ramp_to_zero = v + a * abs(a) / (2.0 * J);
  const double s = value_of(target) >= value_of(ramp_to_zero) ? 1.0 : -1.0;
  S alpha = guarded_sqrt(J * s * (target - v) + a * a / 2.0);
  S hold(0.0);
  if (value_of(alpha) > A) {
    alpha = S(A);
    hold = (s * (target - v) - (2.0 * A * A - a * a) / (2.0 * J)) / A;
  }
  VelocityChange<S> change;
  change.phases[0] = {(alpha - s * a) / J, S(s * J)};
  change.phases[1] = {hold, S(0.0)};
  change.phases[2] = {alpha / J, S(-s * J)};
  // Integrate position and velocity phase by phase (exact for constant jerk).
  S p(0.0), vel = v, acc = a;
  for (const ConstantJerkPhase<S>& phase : change.phases) {
    const S& t = phase.duration;
    p += t * (vel + t * (acc / 2.0 + t * phase.jerk / 6.0));
    vel += t * (acc + t * phase.jerk / 2.0);
    acc += t * phase.jerk;
  }
  change.duration = change.phases[0].duration + change.phases[1].duration + change.phases[2].duration;
  change.displacement = p;
  return change;
}

// The boundary state of a move: velocity and acceleration.
template <typename S>
struct MotionState {
  S velocity{};
  S acceleration{};
};

// The two velocity changes of a move for a cruise velocity vc. The end part is the start part of the mirrored move
// y(s) = -q(T - s), which starts at (v1, -a1): the same displacement, the phases in reverse order.
template <typename S>
struct MoveParts {
  VelocityChange<S> start, end;
  S displacement() const { return start.displacement + end.displacement; }
  S duration() const { return start.duration + end.duration; }
};

template <typename S>
MoveParts<S> move_parts(const MotionState<S>& from, const MotionState<S>& to, const S& cruise_velocity,
                        const JointBounds& bounds) {
  return {velocity_change(from.velocity, from.acceleration, cruise_velocity, bounds),
          velocity_change(to.velocity, S(-to.acceleration), cruise_velocity, bounds)};
}

// A complete one-joint move: seven phases in time order (some of zero length).
struct Move {
  std::array<ConstantJerkPhase<double>, 7> phases{};
  double cruise_velocity = 0.0;  // [/s]
  double cruise_time = 0.0;      // [s]
  double duration() const;
};

// The fastest move of displacement h between the two states. Requires |v| <= V and |a| <= A at both ends.
Move minimum_time_move(double h, const MotionState<double>& from, const MotionState<double>& to,
                       const JointBounds& bounds);

// A move of exactly `duration` (>= the minimum time): the cruise velocity lowered (towards zero) until the move
// takes that long. std::nullopt when no cruise velocity within the limits gives that duration (possible only with
// nonzero boundary velocities, when slowing down would mean reversing past the velocity limit).
std::optional<Move> fixed_time_move(double h, const MotionState<double>& from, const MotionState<double>& to,
                                    const JointBounds& bounds, double duration);

// The highest |velocity| a move reaches inside its first velocity change beyond |v0| and |vc|: where a0 points away
// from vc the velocity first runs on to v0 + a0|a0| / (2J). The NLP bounds it by V.
template <typename S>
S velocity_overshoot(const MotionState<S>& state, double jerk) {
  using std::abs;
  return state.velocity + state.acceleration * abs(state.acceleration) / (2.0 * jerk);
}

namespace internal {
// The minimum-time cruise: vc = +-V with a cruise when even that does not cover h, else the vc whose velocity
// changes alone cover h (the displacement grows monotonically with vc), found by bisection.
struct Cruise {
  double velocity = 0.0;
  double time = 0.0;
  bool at_limit = false;  // vc = +-V (then vc is a constant, not a function of the states)
};
Cruise minimum_time_cruise(double h, const MotionState<double>& from, const MotionState<double>& to,
                           const JointBounds& bounds);
}  // namespace internal

// The minimum time of the move and its exact derivatives with respect to h and the boundary states, for the NLP:
// where vc is interior it is an implicit function of them (D(vc) = h), differentiated by the implicit function
// theorem, dvc = -(dD/dx) / (dD/dvc).
template <int N>
ceres::Jet<double, N> minimum_move_time(const ceres::Jet<double, N>& h, const MotionState<ceres::Jet<double, N>>& from,
                                        const MotionState<ceres::Jet<double, N>>& to, const JointBounds& bounds) {
  using Jet = ceres::Jet<double, N>;
  const internal::Cruise cruise = internal::minimum_time_cruise(
      h.a, {from.velocity.a, from.acceleration.a}, {to.velocity.a, to.acceleration.a}, bounds);
  if (cruise.at_limit) {
    const Jet vc(cruise.velocity);
    const MoveParts<Jet> parts = move_parts(from, to, vc, bounds);
    return parts.duration() + (h - parts.displacement()) / vc;
  }
  // dD/dx at fixed vc, and dD/dvc at fixed states.
  const MoveParts<Jet> at_fixed_vc = move_parts(from, to, Jet(cruise.velocity), bounds);
  using Jet1 = ceres::Jet<double, 1>;
  const MotionState<Jet1> from1{Jet1(from.velocity.a), Jet1(from.acceleration.a)};
  const MotionState<Jet1> to1{Jet1(to.velocity.a), Jet1(to.acceleration.a)};
  const double dD_dvc = move_parts(from1, to1, Jet1(cruise.velocity, 0), bounds).displacement().v[0];
  Jet vc(cruise.velocity);
  if (dD_dvc > 0.0) vc.v = -(at_fixed_vc.displacement().v - h.v) / dD_dvc;
  return move_parts(from, to, vc, bounds).duration();
}

}  // namespace trajan::optimise
