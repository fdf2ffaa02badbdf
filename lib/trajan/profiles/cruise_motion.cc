#include "trajan/profiles/cruise_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace trajan {
namespace {

// The pulse of the fastest change of velocity from (v, a) to (target, 0) under a finite jerk limit: its sign s, its
// peak acceleration alpha and the hold there (velocity_change).
struct Pulse {
  double sign, peak, hold;
};

// The fastest changes of velocity from one state (v, a) to the targets a search tries: what does not depend on the
// target computed once (the kink, where the pulse changes sign: v + a |a| / (2 J), the velocity reached by ramping
// a straight to zero).
struct ChangeFrom {
  double v, a, J, A, inverse_J, kink, half_a2, hold_offset;
  ChangeFrom(double velocity, double acceleration, const MotionLimits& l)
      : v(velocity),
        a(acceleration),
        J(l.jerk),
        A(l.acceleration),
        inverse_J(1.0 / l.jerk),
        kink(velocity + acceleration * std::abs(acceleration) * 0.5 * inverse_J),
        half_a2(acceleration * acceleration / 2.0),
        hold_offset((2.0 * l.acceleration * l.acceleration - acceleration * acceleration) * 0.5 * inverse_J) {}

  // Under a finite jerk limit: alpha^2 = J s (target - v) + a^2 / 2, capped at A with a hold that covers the rest.
  Pulse pulse(double target) const {
    const double s = target >= kink ? 1.0 : -1.0;
    const double alpha = std::sqrt(std::max(0.0, J * s * (target - v) + half_a2));
    if (alpha <= A) return {s, alpha, 0.0};
    return {s, A, (s * (target - v) - hold_offset) / A};
  }
};

// The cruise family at duration T for the cruise velocity vc.
CruiseMotion cruise_move(const MotionState& from, const MotionState& to, const MotionLimits& l, double T, double vc) {
  CruiseMotion m{velocity_change(from.velocity, from.acceleration, vc, l),
                 velocity_change(to.velocity, -to.acceleration, vc, l), vc, 0.0};
  m.cruise_time = T - m.start.duration - m.end.duration;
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

// The fastest change of velocity from (v, a) to (vc, 0) as the search needs it, in closed form: its duration t and
// displacement d, the slope of t in vc (s / alpha, alpha the pulse's peak acceleration: A when held, infinite
// where alpha = 0) and its curvature (-J / (2 alpha^3) unheld, alpha^2 linear in vc; zero held), and half the pulse's
// last ramp alpha / (2 J). The displacement has the slope vc dt/dvc + alpha / (2 J): lengthening the pulse's last ramp
// (alpha free) or its hold by the time that adds dvc ends it dvc faster and alpha dvc / (2 J) further on.
struct ChangeTerms {
  double duration, displacement, slope, curvature, half_last_ramp;
};

// The displacement only where the search asks for it (the miss, not the excess of the changes' duration).
template <bool kDisplacement>
ChangeTerms change_terms(const ChangeFrom& c, double vc) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  const double A = c.A, J = c.J, v = c.v, a = c.a;
  if (!std::isfinite(J)) {
    const double t = std::abs(vc - v) / A;
    return {t, kDisplacement ? t * (v + vc) / 2.0 : 0.0, (vc >= v ? 1.0 : -1.0) / A, 0.0, 0.0};
  }
  const Pulse p = c.pulse(vc);
  const double peak = p.sign * p.peak, rise = (p.peak - p.sign * a) * c.inverse_J, fall = p.peak * c.inverse_J;
  double displacement = 0.0;
  if constexpr (kDisplacement) {
    // Linear acceleration over a phase of length t from a_start to a_end: d = v t + t^2 (2 a_start + a_end) / 6.
    const double at_peak = v + rise * (a + peak) / 2.0, after_hold = at_peak + peak * p.hold;
    displacement = v * rise + rise * rise * (2.0 * a + peak) / 6.0 + p.hold * (at_peak + peak * p.hold / 2.0) +
                   fall * (after_hold + peak * fall / 3.0);
  }
  if (!(p.peak > 0.0)) return {rise + p.hold + fall, displacement, p.sign * kInfinity, -kInfinity, fall / 2.0};
  const double inverse_peak = 1.0 / p.peak;
  return {rise + p.hold + fall, displacement, p.sign * inverse_peak,
          p.hold > 0.0 ? 0.0 : -0.5 * J * inverse_peak * inverse_peak * inverse_peak, fall / 2.0};
}

// The root of a monotone f on [a, b] (f(a), f(b) of opposite signs; f returns {value, slope, curvature}) by Halley
// steps kept inside the bracket, else bisection, from the end nearer the root; to a few bits of the bracket's own
// magnitude: a cruise velocity near zero is resolved relative to itself, since its error is multiplied by the cruise
// time in the end position (a long motion's root lies near d / T, and an absolute 1e-15 left it 1e-6 off at
// T = 1e9 s).
template <typename F>
double monotone_root(F f, double a, double b, std::array<double, 3> at_a, std::array<double, 3> at_b) {
  // The step and how small it must be for x - step to be converged without another evaluation: the next error is
  // about the step cubed (Halley) or squared (Newton), relative to x, so below 1e-6 (1e-8) it is within rounding.
  struct Step {
    double size, converged_below;
  };
  const auto step_of = [](const std::array<double, 3>& at) {
    const auto [value, slope, curvature] = at;
    const double newton = value / slope;
    if (!std::isfinite(curvature)) return Step{newton, 1e-8};
    // Halley: newton / (1 - f f'' / (2 f'^2)), only as a modest correction of Newton's step: where f' nearly vanishes
    // (an interval's end, where the changes fill T) the quadratic model's step is tiny and would stall the iteration
    // far from the root (at 5.3e6 s it took a step within rounding of x for convergence).
    const double denominator = 1.0 - newton * curvature / (2.0 * slope);
    return denominator > 0.5 && denominator < 2.0 ? Step{newton / denominator, 1e-6} : Step{newton, 1e-8};
  };
  const bool a_negative = at_a[0] < 0.0;
  const bool from_a = std::abs(at_a[0]) < std::abs(at_b[0]);
  double x = (from_a ? a : b) - step_of(from_a ? at_a : at_b).size;
  for (int i = 0; i < 200; ++i) {
    if (!(x > std::min(a, b) && x < std::max(a, b))) x = 0.5 * (a + b);
    const std::array<double, 3> at_x = f(x);
    if (at_x[0] == 0.0) return x;
    ((at_x[0] < 0.0) == a_negative ? a : b) = x;
    const double tolerance = std::max(4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b)),
                                      std::numeric_limits<double>::min());
    if (std::abs(b - a) <= tolerance) break;
    const Step step = step_of(at_x);
    x -= step.size;
    // Converged (relative to x itself, not to the bracket, whose far end may be much larger).
    if (std::abs(step.size) <= step.converged_below * std::abs(x) && x > std::min(a, b) && x < std::max(a, b)) break;
  }
  return x;
}

// The cruise family at duration T, solved on its exact structure. Each change's duration is concave in vc on either
// side of its kink w (where the pulse changes sign: w = v + a |a| / (2 J), the velocity reached by ramping a to zero;
// the slope s / alpha falls as alpha grows), so the changes' total t(vc) falls below min(w0, w1), rises above
// max(w0, w1) and is concave between, peaking where both pulses have the same alpha: the cruise velocities whose
// changes fit in T (t <= T) form at most two intervals, ends solved by Halley's method. On them the miss (end
// position minus goal) has the slope (T - t) + (alpha0 + alpha1) / (2 J) >= 0: at most one root in each, by Halley's
// method again. The interval nearer `preferred` is tried first.
std::optional<CruiseMotion> cruise_search(const MotionState& from, const MotionState& to, const MotionLimits& l,
                                          double T, double preferred) {
  const double v_bound = cruise_bound(from, to, l, T);
  // The end change is the start change of the time-reversed motion, from (v1, -a1).
  const double v1 = to.velocity, a1 = -to.acceleration;
  const ChangeFrom start(from.velocity, from.acceleration, l), end(v1, a1, l);
  const auto excess = [&](double vc) {  // t(vc) - T, its slope and curvature
    const ChangeTerms c0 = change_terms<false>(start, vc), c1 = change_terms<false>(end, vc);
    return std::array<double, 3>{c0.duration + c1.duration - T, c0.slope + c1.slope, c0.curvature + c1.curvature};
  };
  const double w0 = start.kink, w1 = end.kink;
  const double low = std::clamp(std::min(w0, w1), -v_bound, v_bound), high = std::clamp(std::max(w0, w1), -v_bound, v_bound);
  // The middle's peak: alpha_up^2 = J (vc - v_up) + a_up^2 / 2 equal to alpha_down^2 = J (v_down - vc) + a_down^2 / 2.
  const bool first_rises = w0 <= w1;
  const double v_up = first_rises ? from.velocity : v1, a_up = first_rises ? from.acceleration : a1;
  const double v_down = first_rises ? v1 : from.velocity, a_down = first_rises ? a1 : from.acceleration;
  const double peak = std::isfinite(l.jerk)
                          ? std::clamp((v_up + v_down) / 2.0 + (a_down * a_down - a_up * a_up) / (4.0 * l.jerk), low, high)
                          : 0.5 * (low + high);
  // The excess at the kinks, each evaluated once and only where needed: where the changes fit at the peak (the
  // usual case) and at the bounds, the peak and the bounds decide.
  std::optional<std::array<double, 3>> low_value, high_value;
  const auto at_low = [&] { return low_value ? *low_value : *(low_value = excess(low)); };
  const auto at_high = [&] { return high_value ? *high_value : *(high_value = low == high ? at_low() : excess(high)); };
  const std::array<double, 3> at_peak = peak == low ? at_low() : peak == high ? at_high() : excess(peak);
  // The ends of the fit beyond the kinks: the bounds themselves where the changes fit there.
  const auto left_end = [&] {
    const std::array<double, 3> at_bound = excess(-v_bound);
    return at_bound[0] <= 0.0 ? -v_bound : monotone_root(excess, low, -v_bound, at_low(), at_bound);
  };
  const auto right_end = [&] {
    const std::array<double, 3> at_bound = excess(v_bound);
    return at_bound[0] <= 0.0 ? v_bound : monotone_root(excess, high, v_bound, at_high(), at_bound);
  };
  std::array<std::array<double, 2>, 2> intervals{};
  int count = 0;
  if (at_peak[0] <= 0.0) {
    intervals[count++] = {left_end(), right_end()};
  } else {
    if (at_low()[0] <= 0.0) intervals[count++] = {left_end(), monotone_root(excess, low, peak, at_low(), at_peak)};
    if (at_high()[0] <= 0.0) intervals[count++] = {monotone_root(excess, peak, high, at_peak, at_high()), right_end()};
  }
  if (count == 2 && std::abs(preferred - intervals[1][0]) < std::abs(preferred - intervals[0][1])) {
    std::swap(intervals[0], intervals[1]);
  }
  // The miss, its slope (T - t) + (alpha0 + alpha1) / (2 J) and its curvature -t' + (alpha0' + alpha1') / (2 J),
  // alpha' = J s / (2 alpha) unheld: -3 s / (4 alpha) per change, -s / A held.
  const auto miss = [&](double vc) {
    const ChangeTerms c0 = change_terms<true>(start, vc), c1 = change_terms<true>(end, vc);
    const double cruise = T - c0.duration - c1.duration;
    const auto curvature = [](const ChangeTerms& c) { return c.curvature == 0.0 ? -c.slope : -0.75 * c.slope; };
    return std::array<double, 3>{from.position + c0.displacement + vc * cruise + c1.displacement - to.position,
                                 cruise + c0.half_last_ramp + c1.half_last_ramp, curvature(c0) + curvature(c1)};
  };
  const double t_tol = 1e-12 * std::max(1.0, T);
  for (int k = 0; k < count; ++k) {
    const auto [lo, hi] = intervals[k];
    const std::array<double, 3> at_lo = miss(lo), at_hi = miss(hi);
    if (at_lo[0] > 0.0 || at_hi[0] < 0.0) continue;
    const double root = at_lo[0] == 0.0 ? lo : at_hi[0] == 0.0 ? hi : monotone_root(miss, lo, hi, at_lo, at_hi);
    CruiseMotion best = cruise_move(from, to, l, T, root);
    if (best.cruise_time >= -t_tol) {
      best.cruise_time = std::max(best.cruise_time, 0.0);
      return best;
    }
  }
  return std::nullopt;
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
  const auto [s, alpha, hold] = ChangeFrom(v, a, l).pulse(target);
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
  const auto excess = [&](double vc) { return cruise_move(from, to, limits, 0.0, vc); };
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
