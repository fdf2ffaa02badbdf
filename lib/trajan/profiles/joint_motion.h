#pragma once

// One joint's motion as constant-jerk phases (what the jerk-limited solver returns), with the queries on it: the state
// at a time, the position's extrema, the first passage of a position.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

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

// The state after a phase of constant jerk of duration t. An acceleration ramped to zero within rounding is zero:
// the solver's pulses end at a = 0 before a cruise, and a residue of eps |a| held through a long cruise would grow
// into its velocity and position (1e-10 and 1e-3 after 1.4e7 s, far beyond the solver's verification).
inline MotionState advanced(const MotionState& s, double t, double jerk) {
  double acceleration = s.acceleration + t * jerk;
  if (std::abs(acceleration) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(s.acceleration)) {
    acceleration = 0.0;
  }
  return {s.position + t * (s.velocity + t * (s.acceleration / 2.0 + t * jerk / 6.0)),
          s.velocity + t * (s.acceleration + t * jerk / 2.0), acceleration};
}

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
  // Only the phases in use are copied, and the spare ones are never initialised: a motion is returned by value and
  // copied several times by every solve, and the whole array is 20 times larger than a typical motion's phases.
  JointMotion(const JointMotion& other) { *this = other; }
  JointMotion& operator=(const JointMotion& other) {
    if (this == &other) return *this;
    std::copy_n(other.phases_, other.count_, phases_);
    count_ = other.count_;
    start_ = other.start_, end_ = other.end_;
    duration_ = other.duration_, brake_duration_ = other.brake_duration_;
    return *this;
  }

  // Appends a phase of constant jerk starting from the current end state (phases of zero length are skipped).
  void append(double duration, double jerk);
  // Appends a phase starting from a given acceleration (the jump of an infinite jerk limit).
  void append_from(double duration, double acceleration, double jerk);
  // Appends a cruise: zero acceleration and jerk at exactly `velocity`, the velocity the phases before it were solved
  // to reach. Chaining would start it from their rounded end velocity instead (off by about eps |v0|), an error the
  // cruise time multiplies in every later position (1e-6 after 1e9 s, beyond the solver's verification).
  void append_cruise(double duration, double velocity);

  std::span<const MotionPhase> phases() const { return {phases_, static_cast<std::size_t>(count_)}; }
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
  union {  // the first count_ in use (no constructor runs for the others)
    MotionPhase phases_[kMaxPhases];
  };
  int count_ = 0;
  MotionState start_, end_;
  double duration_ = 0.0;
  double brake_duration_ = 0.0;
};

// The velocity a state runs on to while its acceleration is brought to zero at full jerk, v + a|a| / (2J) (v under an
// infinite jerk limit): beyond the velocity limit, the state cannot be held within it.
inline double velocity_overshoot(double velocity, double acceleration, double jerk) {
  return jerk < std::numeric_limits<double>::infinity()
             ? velocity + acceleration * (acceleration < 0.0 ? -acceleration : acceleration) / (2.0 * jerk)
             : velocity;
}

}  // namespace trajan
