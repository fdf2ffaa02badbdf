#include "trajan/optimise/jerk_limited_move.h"

#include <algorithm>
#include <cmath>

namespace trajan::optimise {
namespace {

using State = MotionState;

double displacement_at(double vc, const State& from, const State& to, const JointBounds& bounds) {
  return move_parts(from, to, vc, bounds).displacement();
}

// The root of f on [lo, hi] given f(lo) and f(hi) of opposite signs, to the last bit.
template <typename F>
double bisect(F f, double lo, double hi) {
  const bool rising = f(lo) < 0.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;  // adjacent doubles (lo may lie above hi)
    ((f(mid) < 0.0) == rising ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Move assemble(const MoveParts& parts, double cruise_velocity, double cruise_time) {
  Move move;
  for (int k = 0; k < 3; ++k) move.phases[k] = parts.start.phases[k];
  move.phases[3] = {cruise_time, 0.0};
  for (int k = 0; k < 3; ++k) move.phases[4 + k] = parts.end.phases[2 - k];
  move.cruise_velocity = cruise_velocity;
  move.cruise_time = cruise_time;
  return move;
}


// The minimum-time cruise: vc = +-V with a cruise when even that does not cover h, else the vc whose velocity
// changes alone cover h (the displacement grows monotonically with vc for zero boundary accelerations), by bisection.
struct Cruise {
  double velocity = 0.0;
  double time = 0.0;
};


Cruise minimum_time_cruise(double h, const State& from, const State& to, const JointBounds& bounds) {
  const double V = bounds.velocity;
  const auto excess = [&](double vc) { return displacement_at(vc, from, to, bounds) - h; };
  const double at_top = excess(V);
  if (at_top <= 0.0) return {V, -at_top / V};
  const double at_bottom = excess(-V);
  if (at_bottom >= 0.0) return {-V, at_bottom / V};
  return {bisect(excess, -V, V), 0.0};
}

}  // namespace

VelocityChange velocity_change(const MotionState& from, double target, const JointBounds& bounds) {
  const double J = bounds.jerk, A = bounds.acceleration, v = from.velocity, a = from.acceleration;
  const double s = target >= velocity_overshoot(from, J) ? 1.0 : -1.0;
  double alpha = std::sqrt(std::max(0.0, J * s * (target - v) + a * a / 2.0)), hold = 0.0;
  if (alpha > A) {
    alpha = A;
    hold = (s * (target - v) - (2.0 * A * A - a * a) / (2.0 * J)) / A;
  }
  VelocityChange change;
  change.phases = {{{(alpha - s * a) / J, s * J}, {hold, 0.0}, {alpha / J, -s * J}}};
  double p = 0.0, vel = v, acc = a;
  for (const ConstantJerkPhase<double>& phase : change.phases) {
    advance(p, vel, acc, phase.duration, phase.jerk);
    change.duration += phase.duration;
  }
  change.displacement = p;
  return change;
}

MoveParts move_parts(const MotionState& from, const MotionState& to, double cruise_velocity,
                     const JointBounds& bounds) {
  return {velocity_change(from, cruise_velocity, bounds),
          velocity_change({to.velocity, -to.acceleration}, cruise_velocity, bounds)};
}

double Move::duration() const {
  double total = 0.0;
  for (const ConstantJerkPhase<double>& p : phases) total += p.duration;
  return total;
}


Move minimum_time_move(double h, const State& from, const State& to, const JointBounds& bounds) {
  const Cruise cruise = minimum_time_cruise(h, from, to, bounds);
  return assemble(move_parts(from, to, cruise.velocity, bounds), cruise.velocity, cruise.time);
}

std::optional<Move> fixed_time_move(double h, const State& from, const State& to, const JointBounds& bounds,
                                    double duration) {
  const Cruise fastest = minimum_time_cruise(h, from, to, bounds);
  const MoveParts fastest_parts = move_parts(from, to, fastest.velocity, bounds);
  const double spare = duration - (fastest_parts.duration() + fastest.time);
  if (spare < -1e-9 * std::max(1.0, duration)) return std::nullopt;
  if (spare <= 0.0 || fastest.velocity == 0.0) {
    return assemble(fastest_parts, fastest.velocity, fastest.time + std::max(spare, 0.0));
  }
  // With cruise time tc(vc) = duration - (change durations), the displacement misses h by
  // F(vc) = D(vc) + vc tc(vc) - h, which is vc * spare > 0 at the fastest vc (for vc > 0) and falls as vc moves
  // towards zero and beyond. Scan towards -sign(vc) V for the first sign change with tc >= 0, then bisect.
  const double direction = fastest.velocity > 0.0 ? -1.0 : 1.0;
  const auto cruise_time = [&](double vc) { return duration - move_parts(from, to, vc, bounds).duration(); };
  const auto miss = [&](double vc) {
    return direction * (displacement_at(vc, from, to, bounds) + vc * cruise_time(vc) - h);
  };
  constexpr int kScanSteps = 64;
  const double far_end = direction * bounds.velocity;
  double previous = fastest.velocity;
  for (int step = 1; step <= kScanSteps; ++step) {
    const double vc = fastest.velocity + (far_end - fastest.velocity) * step / kScanSteps;
    if (cruise_time(vc) < 0.0) continue;
    if (miss(vc) >= 0.0) {
      const double root = bisect(miss, previous, vc);
      const double tc = cruise_time(root);
      if (tc < -1e-9 * std::max(1.0, duration)) return std::nullopt;
      return assemble(move_parts(from, to, root, bounds), root, std::max(tc, 0.0));
    }
    previous = vc;
  }
  return std::nullopt;
}

}  // namespace trajan::optimise
