#pragma once

// Constant-jerk phases, the building block of every jerk-limited profile (double-S, its blends through via points,
// the minimum-time transcription).

namespace trajan {

// A phase of constant jerk; a template because the minimum-time transcription differentiates its durations
// (ceres::Jet, second-order forward mode).
template <typename S>
struct ConstantJerkPhase {
  S duration{};  // [s]
  S jerk{};      // [/s^3]
};

// Position, velocity and acceleration carried exactly over a phase of constant jerk.
template <typename S>
void advance(S& position, S& velocity, S& acceleration, const S& duration, const S& jerk) {
  const S& t = duration;
  position += t * (velocity + t * (acceleration / 2.0 + t * jerk / 6.0));
  velocity += t * (acceleration + t * jerk / 2.0);
  acceleration += t * jerk;
}

}  // namespace trajan
