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
// from vc, where it peaks at v + a|a| / (2J) (`velocity_overshoot`). The NLP's seeds and the single-segment optimum
// come from here.

#include <array>
#include <optional>

#include "trajan/core/constant_jerk.h"

namespace trajan::optimise {

struct JointBounds {
  double velocity = 0.0;      // V > 0 [/s]
  double acceleration = 0.0;  // A > 0 [/s^2]
  double jerk = 0.0;          // J > 0 [/s^3]
};

// The boundary state of a move: velocity and acceleration.
struct MotionState {
  double velocity = 0.0;      // [/s]
  double acceleration = 0.0;  // [/s^2]
};

// The fastest change from (v, a) to (target, 0): ramp the acceleration to the pulse peak s * alpha at jerk s * J,
// hold it, ramp it back to zero. s = +1 when the target lies above the velocity reached by ramping a straight to
// zero, v + a|a| / (2J); the peak is alpha^2 = J s (target - v) + a^2 / 2, capped at A with a hold that covers the
// rest. Requires |a| <= A.
struct VelocityChange {
  std::array<ConstantJerkPhase<double>, 3> phases{};
  double duration = 0.0;      // [s]
  double displacement = 0.0;  // [rad | m], integral of the velocity over the change
};
VelocityChange velocity_change(const MotionState& from, double target, const JointBounds& bounds);

// The two velocity changes of a move for a cruise velocity vc. The end part is the start part of the mirrored move
// y(s) = -q(T - s), which starts at (v1, -a1): the same displacement, the phases in reverse order.
struct MoveParts {
  VelocityChange start, end;
  double displacement() const { return start.displacement + end.displacement; }
  double duration() const { return start.duration + end.duration; }
};
MoveParts move_parts(const MotionState& from, const MotionState& to, double cruise_velocity, const JointBounds& bounds);

// A complete one-joint move: seven phases in time order (some of zero length).
struct Move {
  std::array<ConstantJerkPhase<double>, 7> phases{};
  double cruise_velocity = 0.0;  // [/s]
  double cruise_time = 0.0;      // [s]
  double duration() const;
};

// The fastest move of displacement h between the two states: vc = +-V with a cruise when even that does not cover h,
// else the vc whose velocity changes alone cover h (found by bisection). Requires |v| <= V and |a| <= A at both
// ends.
Move minimum_time_move(double h, const MotionState& from, const MotionState& to, const JointBounds& bounds);

// A move of exactly `duration` (>= the minimum time): the cruise velocity lowered (towards zero) until the move
// takes that long. std::nullopt when no cruise velocity within the limits gives that duration (possible only with
// nonzero boundary velocities, when slowing down would mean reversing past the velocity limit).
std::optional<Move> fixed_time_move(double h, const MotionState& from, const MotionState& to,
                                    const JointBounds& bounds, double duration);

// The velocity a state runs on to while its acceleration is brought to zero at full jerk, v + a|a| / (2J): beyond
// the limit, the state cannot be held within it.
inline double velocity_overshoot(const MotionState& state, double jerk) {
  return state.velocity + state.acceleration * (state.acceleration < 0 ? -state.acceleration : state.acceleration) /
                              (2.0 * jerk);
}

}  // namespace trajan::optimise
