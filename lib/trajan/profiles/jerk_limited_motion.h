#pragma once

// The one jerk-limited state-to-state solver of trajan (DESIGN.md, profiles/): one joint from any (q0, v0, a0) to any
// (q1, v1, a1) under |v| <= V, |a| <= A, |j| <= J, in the least time (`time_optimal_motion`) or in a given time
// (`motion_of_duration`), and the durations a joint cannot take (`blocked`), which time synchronisation must skip.
//
// Structure of the time optimum (Pontryagin with the state constraints |a| <= A, |v| <= V): bang-bang in jerk, at
// most seven phases with the jerks (j, 0, -j, 0, -j, 0, j), j = +-J, where the zero-jerk phases hold a = +-A or
// cruise at v = +-V with a = 0. Away from the velocity limit the two middle ramps merge, and the acceleration runs
// a0 -> peak p -> trough m -> a1 (p = A with a hold, m = -A with a hold, or neither). Each of these families has as
// many unknowns as equations (final v and q; the final a fixes the ramps): VEL is closed form, ACC0_ACC1 a
// quadratic, ACC0, ACC1 and NONE a quartic in the middle ramp's duration (the derivation is in the .cc). All roots of
// all families for both signs of j are verified by integrating their phases; the fastest valid one is the optimum,
// and the others are the ends of the blocked intervals of durations (Kroeger 2010, Berscheid & Kroeger 2021).
//
// A start state beyond the limits (|v0| > V, |a0| > A, or an acceleration that will carry the velocity past V before
// it can be brought to zero) is first braked into them by the fastest admissible profile (full jerk against the
// violation, then a hold at the acceleration limit); the motion then starts from the braked state. An infinite jerk
// limit gives the time-optimal trapezoid (accelerations may jump, the boundary accelerations are not kept).

#include <array>
#include <limits>
#include <optional>
#include <span>

#include "trajan/core/constant_jerk.h"

namespace trajan {

// Per-joint limits of one motion: V, A > 0, J > 0 or +infinity (V or A may be +infinity when J is finite).
struct MotionLimits {
  double velocity = 0.0;      // [/s]
  double acceleration = 0.0;  // [/s^2]
  double jerk = 0.0;          // [/s^3]
};

struct MotionState {
  double position = 0.0;      // [rad | m]
  double velocity = 0.0;      // [/s]
  double acceleration = 0.0;  // [/s^2]
};

// One phase of constant jerk and the state it starts from (a phase's start acceleration may differ from the
// previous phase's end only under an infinite jerk limit).
struct MotionPhase {
  double duration = 0.0;  // [s]
  double jerk = 0.0;      // [/s^3]
  MotionState start;
};

// Where a joint's position is smallest and largest, and when.
struct PositionExtrema {
  double min = 0.0, min_time = 0.0;  // [rad | m], [s]
  double max = 0.0, max_time = 0.0;
};

// One joint's motion: a brake (possibly empty) followed by at most seven phases, or a blend of two such motions.
class JointMotion {
 public:
  static constexpr int kMaxPhases = 20;

  explicit JointMotion(const MotionState& start = {}) : start_(start), end_(start) {}

  // Appends a phase of constant jerk starting from the current end state (phases of zero length are skipped).
  void append(double duration, double jerk);
  // Appends a phase starting from a given acceleration (the jump of an infinite jerk limit).
  void append_from(double duration, double acceleration, double jerk);

  std::span<const MotionPhase> phases() const { return {phases_.data(), static_cast<std::size_t>(count_)}; }
  const MotionState& start() const { return start_; }
  const MotionState& end() const { return end_; }
  double duration() const { return duration_; }
  double brake_duration() const { return brake_duration_; }
  void mark_brake_end() { brake_duration_ = duration_; }

  // The state at time t in [0, duration()] (clamped).
  MotionState state_at(double t) const;
  // The position's extrema over the motion (at the ends or where the velocity crosses zero).
  PositionExtrema position_extrema() const;
  // The first time the position equals q, or std::nullopt when it never does.
  std::optional<double> first_time_at(double q) const;

 private:
  std::array<MotionPhase, kMaxPhases> phases_{};
  int count_ = 0;
  MotionState start_, end_;
  double duration_ = 0.0;
  double brake_duration_ = 0.0;
};

// The durations a joint cannot take beyond its minimum: at most two open intervals (lower, upper).
struct BlockedIntervals {
  std::array<std::array<double, 2>, 2> interval{};
  int count = 0;
  // The smallest duration >= t that is not blocked.
  double next_feasible(double t) const;
};

// The time optimum and the blocked durations of one joint, and the durations of every valid family solution
// (ascending, the optimum first, the brake included): each is feasible exactly, the ends of blocked intervals among
// them.
struct JointTiming {
  JointMotion fastest;
  BlockedIntervals blocked;
  std::array<double, 16> solutions{};
  int solution_count = 0;
};

// Throws InvalidInput naming the quantity and value when a limit is not positive, the target lies beyond the limits
// (|v1| > V, |a1| > A, or a1 that must have been reached from beyond V), or the braked start cannot be held within
// the limits (only when A^2 > 4 J V, where full acceleration cannot be used).
JointTiming plan_joint_motion(const MotionState& from, const MotionState& to, const MotionLimits& limits);
JointMotion time_optimal_motion(const MotionState& from, const MotionState& to, const MotionLimits& limits);

// A motion of exactly `duration` (the braked start included): a cruise at the velocity that takes that long between
// the fastest changes of velocity, or, where no cruise fits, the convex combination of two motions of that duration
// whose end positions bracket q1 (every limit is convex in the jerk, so it holds for the combination).
// std::nullopt when the duration is below the minimum or blocked.
std::optional<JointMotion> motion_of_duration(const MotionState& from, const MotionState& to,
                                              const MotionLimits& limits, double duration);
// The same with the joint's timing already planned (plan_joint_motion of the same states and limits).
std::optional<JointMotion> motion_of_duration(const MotionState& from, const MotionState& to,
                                              const MotionLimits& limits, double duration, const JointTiming& timing);

// The velocity a state runs on to while its acceleration is brought to zero at full jerk, v + a|a| / (2J) (v under an
// infinite jerk limit): beyond the velocity limit, the state cannot be held within it.
inline double velocity_overshoot(double velocity, double acceleration, double jerk) {
  return jerk < std::numeric_limits<double>::infinity()
             ? velocity + acceleration * (acceleration < 0.0 ? -acceleration : acceleration) / (2.0 * jerk)
             : velocity;
}

// ---------------------------------------------------------------------------------------------------------------
// The cruise family: the fastest change of velocity to (vc, 0), a cruise at vc, the fastest change from (vc, 0) to the
// goal. The fixed-duration search starts with it, and the min-time transcription is written in it (optimise/).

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
