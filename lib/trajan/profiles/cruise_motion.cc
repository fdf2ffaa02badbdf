#include "trajan/profiles/cruise_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace trajan {
namespace {

// The cruise family at duration T for the cruise velocity vc, and how far it ends from the goal.
struct CruiseMove {
  CruiseMotion motion;
  double miss;  // end position minus goal position
};

CruiseMove cruise_move(const MotionState& from, const MotionState& to, const MotionLimits& l, double T, double vc) {
  CruiseMove m{{velocity_change(from.velocity, from.acceleration, vc, l),
                velocity_change(to.velocity, -to.acceleration, vc, l), vc, 0.0},
               0.0};
  m.motion.cruise_time = T - m.motion.start.duration - m.motion.end.duration;
  m.miss = from.position + m.motion.displacement() - to.position;
  return m;
}

// The largest cruise velocity the search considers: V, or where V is infinite one beyond any reachable in T.
double cruise_bound(const MotionState& from, const MotionState& to, const MotionLimits& l, double T) {
  if (std::isfinite(l.velocity)) return l.velocity;
  return std::max(std::abs(from.velocity), std::abs(to.velocity)) +
         (std::isfinite(l.acceleration) ? l.acceleration : l.jerk * T) * T;
}

// The root of f on [lo, hi] given the signs at the ends differ, to the last bit.
template <typename F>
double bisect(F f, double lo, double hi) {
  const bool rising = f(lo) < 0.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    ((f(mid) < 0.0) == rising ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The root of f on [a, b] given fa = f(a), fb = f(b) of opposite signs: regula falsi with the Illinois correction
// (superlinear, the bracket kept), to a few bits of the bracket's own magnitude: a cruise velocity near zero is
// resolved relative to itself, since its error is multiplied by the cruise time in the end position (a long
// motion's root lies near d / T, and an absolute 1e-15 left it 1e-6 off at T = 1e9 s).
template <typename F>
double illinois(F f, double a, double b, double fa, double fb) {
  int side = 0;
  for (int i = 0; i < 200; ++i) {
    const double tolerance = 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
    if (std::abs(b - a) <= std::max(tolerance, std::numeric_limits<double>::min())) break;
    const double c = (a * fb - b * fa) / (fb - fa);
    const double fc = f(c);
    if (fc == 0.0) return c;
    if ((fc > 0.0) == (fb > 0.0)) {
      b = c, fb = fc;
      if (side == -1) fa /= 2.0;
      side = -1;
    } else {
      a = c, fa = fc;
      if (side == 1) fb /= 2.0;
      side = 1;
    }
  }
  return std::abs(fa) < std::abs(fb) ? a : b;
}

// The cruise velocities whose velocity changes fit in T form an interval about the vc of the quickest changes (the
// change durations fall towards it from either side); it is found first, then the miss is scanned over it for a sign
// change, from the end nearer `preferred`.
std::optional<CruiseMotion> cruise_search(const MotionState& from, const MotionState& to, const MotionLimits& l,
                                          double T, double preferred) {
  const double v_bound = cruise_bound(from, to, l, T);
  const auto changes = [&](double vc) { return T - cruise_move(from, to, l, T, vc).motion.cruise_time; };
  // The quickest changes lie between the velocities each change reaches by ramping its acceleration to zero.
  const double w0 = velocity_overshoot(from.velocity, from.acceleration, l.jerk),
               w1 = velocity_overshoot(to.velocity, -to.acceleration, l.jerk);
  double lo = std::clamp(std::min(w0, w1), -v_bound, v_bound), hi = std::clamp(std::max(w0, w1), -v_bound, v_bound);
  // Golden section towards the quickest changes, stopping at the first cruise velocity whose changes fit in T.
  double quickest = 0.5 * (lo + hi);
  for (int i = 0; i < 100 && changes(quickest) > T && hi - lo > 1e-15 * std::max(1.0, v_bound); ++i) {
    const double a = lo + 0.381966 * (hi - lo), b = hi - 0.381966 * (hi - lo);
    const double ca = changes(a), cb = changes(b);
    if (ca < cb) {
      hi = b;
      quickest = a;
    } else {
      lo = a;
      quickest = b;
    }
    if (std::min(ca, cb) <= T) break;
  }
  if (changes(quickest) > T) return std::nullopt;
  const auto fits = [&](double vc) { return changes(vc) - T; };
  const double at_quickest = fits(quickest), at_low = fits(-v_bound), at_high = fits(v_bound);
  const double low_end = at_low <= 0.0 ? -v_bound : illinois(fits, -v_bound, quickest, at_low, at_quickest);
  const double high_end = at_high <= 0.0 ? v_bound : illinois(fits, quickest, v_bound, at_quickest, at_high);
  // From `preferred` (clamped into the interval) towards the far side of zero first (slowing down), then the rest.
  const double start = std::clamp(preferred, low_end, high_end);
  const double towards = preferred > 0.0 ? low_end : high_end, away = towards == low_end ? high_end : low_end;
  // The change durations need not be unimodal in vc: samples (and roots) whose cruise would be negative are skipped.
  const auto miss = [&](double vc) { return cruise_move(from, to, l, T, vc).miss; };
  const double t_tol = 1e-12 * std::max(1.0, T);
  // From `start` towards each end: the first sign change of the miss between samples whose cruise is not negative,
  // its root by Illinois.
  const auto scan = [&](int samples) -> std::optional<CruiseMotion> {
    for (const auto& [first, last] : {std::pair{start, towards}, std::pair{start, away}}) {
      if (first == last) continue;
      double previous_vc = first, previous_miss = 0.0;
      bool have_previous = false;
      for (int k = 0; k <= samples; ++k) {
        const double vc = k == samples ? last : first + (last - first) * k / samples;
        const CruiseMove sample = cruise_move(from, to, l, T, vc);
        if (sample.motion.cruise_time < -t_tol) {
          have_previous = false;
          continue;
        }
        const double m = sample.miss;
        if (m == 0.0 || (have_previous && (m > 0.0) != (previous_miss > 0.0))) {
          const double root = m == 0.0 ? vc : illinois(miss, previous_vc, vc, previous_miss, m);
          CruiseMotion best = cruise_move(from, to, l, T, root).motion;
          if (best.cruise_time >= -t_tol) {
            best.cruise_time = std::max(best.cruise_time, 0.0);
            return best;
          }
        }
        previous_vc = vc;
        previous_miss = m;
        have_previous = true;
      }
    }
    return std::nullopt;
  };
  // A coarse scan first (the miss is mostly monotone there), a fine one where it finds no sign change.
  if (std::optional<CruiseMotion> found = scan(4)) return found;
  return scan(32);
}

}  // namespace

// The fastest change of velocity from (v, a) to (target, 0): a pulse of acceleration of sign s (s = +1 when the
// target lies above the velocity reached by ramping a straight to zero) with peak alpha, alpha^2 =
// J s (target - v) + a^2 / 2, capped at A with a hold that covers the rest (B&M 2008 §3.4).
VelocityChange velocity_change(double v, double a, double target, const MotionLimits& l) {
  const double J = l.jerk, A = l.acceleration;
  VelocityChange change;
  if (!std::isfinite(J)) {
    const double s = target >= v ? 1.0 : -1.0;
    const double t = std::abs(target - v) / A;
    change.phases[0] = {t, s * A};
    change.duration = t;
    change.displacement = t * (v + target) / 2.0;
    return change;
  }
  const double s = target >= v + a * std::abs(a) / (2.0 * J) ? 1.0 : -1.0;
  double alpha = std::sqrt(std::max(0.0, J * s * (target - v) + a * a / 2.0)), hold = 0.0;
  if (alpha > A) {
    alpha = A;
    hold = (s * (target - v) - (2.0 * A * A - a * a) / (2.0 * J)) / A;
  }
  change.phases = {{{(alpha - s * a) / J, s * J}, {hold, 0.0}, {alpha / J, -s * J}}};
  MotionState st{0.0, v, a};
  for (const ConstantJerkPhase<double>& p : change.phases) {
    st = advanced(st, p.duration, p.jerk);
    change.duration += p.duration;
  }
  change.displacement = st.position;
  return change;
}


double CruiseMotion::duration() const { return start.duration + cruise_time + end.duration; }
double CruiseMotion::displacement() const {
  return start.displacement + cruise_velocity * cruise_time + end.displacement;
}

JointMotion cruise_motion(const JointMotion& before, const CruiseMotion& c, const MotionLimits& limits) {
  JointMotion motion = before;
  const bool jumps = !std::isfinite(limits.jerk);
  const auto add = [&](double t, double j) { jumps ? motion.append_from(t, j, 0.0) : motion.append(t, j); };
  for (const ConstantJerkPhase<double>& p : c.start.phases) add(p.duration, p.jerk);
  motion.append_cruise(c.cruise_time, c.cruise_velocity);
  // y(s) = -q(T - s) has q's jerk and the opposite acceleration, its phases in reverse order.
  for (int k = 2; k >= 0; --k) add(c.end.phases[k].duration, (jumps ? -1.0 : 1.0) * c.end.phases[k].jerk);
  return motion;
}

CruiseMotion fastest_cruise(const MotionState& from, const MotionState& to, const MotionLimits& limits) {
  const double v_bound = cruise_bound(from, to, limits, 1.0);
  const auto excess = [&](double vc) { return cruise_move(from, to, limits, 0.0, vc).motion; };
  const double h = to.position - from.position;
  // With no cruise, the displacement of the two changes grows with vc (B&M 2008 §3.4): at +-V a cruise covers the
  // rest, in between the vc whose changes alone cover h.
  CruiseMotion top = excess(v_bound);
  top.cruise_time = 0.0;
  const double at_top = top.start.displacement + top.end.displacement - h;
  if (at_top <= 0.0) return {top.start, top.end, v_bound, -at_top / v_bound};
  CruiseMotion bottom = excess(-v_bound);
  const double at_bottom = bottom.start.displacement + bottom.end.displacement - h;
  if (at_bottom >= 0.0) return {bottom.start, bottom.end, -v_bound, at_bottom / v_bound};
  const double vc = bisect(
      [&](double v) {
        const CruiseMotion c = excess(v);
        return c.start.displacement + c.end.displacement - h;
      },
      -v_bound, v_bound);
  CruiseMotion c = excess(vc);
  c.cruise_time = 0.0;
  return c;
}

std::optional<CruiseMotion> cruise_of_duration(const MotionState& from, const MotionState& to,
                                               const MotionLimits& limits, double duration, double preferred) {
  // A joint at rest that stays put (common: it does not take part in a move) waits, exactly. The search would
  // return a cruise velocity of rounding size whose changes a verification on the motion's own scale refuses.
  const bool stays = from.position == to.position && from.velocity == 0.0 && from.acceleration == 0.0 &&
                     to.velocity == 0.0 && to.acceleration == 0.0;
  if (stays && duration >= 0.0) return CruiseMotion{{}, {}, 0.0, duration};
  if (std::optional<CruiseMotion> found = cruise_search(from, to, limits, duration, preferred)) return found;
  // At the fastest member's own duration the feasible cruise velocities shrink to one, where a scan finds no sign
  // change: the fastest member itself, its cruise lengthened by what rounding leaves (or, at vc = 0, any wait).
  CruiseMotion fastest = fastest_cruise(from, to, limits);
  const double spare = duration - fastest.duration();
  if (spare < -1e-9 * std::max(1.0, duration)) return std::nullopt;
  if (spare <= 1e-12 * std::max(1.0, duration) || fastest.cruise_velocity == 0.0) {
    fastest.cruise_time += std::max(spare, 0.0);
    return fastest;
  }
  return std::nullopt;
}

}  // namespace trajan
