#pragma once

// The cruise family of jerk-limited motions: the fastest change of velocity to (vc, 0), a cruise at vc, the fastest
// change from (vc, 0) to the goal. The fixed-duration search of jerk_limited_motion.h starts with it, and the min-time
// transcription is written in it (optimise/min_time.h).

#include <array>
#include <optional>

#include "trajan/core/constant_jerk.h"
#include "trajan/profiles/joint_motion.h"

namespace trajan {

// The fastest change of velocity from (v, a) to (target, 0): a pulse of acceleration of sign s (s = +1 when the
// target lies above the velocity reached by ramping a straight to zero, v + a|a| / (2J)) with peak alpha,
// alpha^2 = J s (target - v) + a^2 / 2, capped at A with a hold that covers the rest (B&M 2008 §3.4). Requires
// |a| <= A. Under an infinite jerk limit one phase whose `jerk` slot holds its acceleration.
struct VelocityChange {
  std::array<ConstantJerkPhase<double>, 3> phases{};
  double duration = 0.0;      // [s]
  double displacement = 0.0;  // [rad | m]
};
VelocityChange velocity_change(double velocity, double acceleration, double target, const MotionLimits& limits);

// The end change is the start change of the time-reversed motion y(s) = -q(T - s), which starts at (v1, -a1): the
// same displacement and jerks, its phases in reverse order.
struct CruiseMotion {
  VelocityChange start, end;
  double cruise_velocity = 0.0;  // [/s]
  double cruise_time = 0.0;      // [s]
  double duration() const;
  double displacement() const;
};

// The fastest member of the family (not in general the time optimum: time_optimal_motion is): vc = +-V with a cruise
// when even that does not cover the displacement, else the vc whose changes alone cover it.
CruiseMotion fastest_cruise(const MotionState& from, const MotionState& to, const MotionLimits& limits);
// A member of exactly `duration`, the first found from the end of the feasible cruise velocities nearer
// `preferred`; std::nullopt when none takes that long.
std::optional<CruiseMotion> cruise_of_duration(const MotionState& from, const MotionState& to,
                                               const MotionLimits& limits, double duration, double preferred);
// Its phases appended to `before` (a braked start, or an empty motion).
JointMotion cruise_motion(const JointMotion& before, const CruiseMotion& cruise, const MotionLimits& limits);

}  // namespace trajan
