#include "trajan/profiles/jerk_limited_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "trajan/core/error.h"
#include "trajan/core/polynomial.h"
#include "trajan/profiles/cruise_motion.h"

namespace trajan {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------------------------
// The problem in a frame where the first jerk is +J: dir = +1 is the problem itself, dir = -1 its mirror image
// (every position, velocity and acceleration negated). Displacement h = q1 - q0.
struct Frame {
  double h, v0, a0, vf, af;
  double V, A, J;
  double dir;
};

Frame mirrored(const Frame& f) {
  return {-f.h, -f.v0, -f.a0, -f.vf, -f.af, f.V, f.A, f.J, -f.dir};
}

// A candidate of up to seven constant-jerk phases in the frame.
struct Candidate {
  std::array<std::array<double, 2>, 7> phase;  // duration, jerk (the first `count` set)
  int count = 0;
  double duration = 0.0;
  void add(double t, double jerk) {
    phase[count++] = {t, jerk};
    duration += t;
  }
};

// The state a candidate ends in from (0, v0, a0), negative durations of rounding size taken as zero.
MotionState end_of(const Candidate& c, double v0, double a0) {
  MotionState s{0.0, v0, a0};
  for (int k = 0; k < c.count; ++k) s = advanced(s, std::max(c.phase[k][0], 0.0), c.phase[k][1]);
  return s;
}

// Tolerances of the verification, relative to the problem's own scales.
struct Tolerance {
  double time, position, velocity, acceleration;
};

Tolerance tolerance_of(const Frame& f) {
  // Scales of the motion itself, not of the limits alone (a 1e-7 move under V = 100 was accepted standing still): the
  // velocity it can reach (V, or less where the displacement's own peak velocity under J, or under A where J is
  // infinite, is smaller), its boundary velocities and the velocity a boundary acceleration ramps through (which
  // alone sets the scale of a zero displacement); its acceleration likewise.
  const bool ramps = std::isfinite(f.J);
  const double h = std::abs(f.h);
  double v_reach = f.V;  // the roots only where they lower it (A * h and J * h^2 skipped where infinite: inf * 0)
  if (std::isfinite(f.A) && f.A * h < v_reach * v_reach) v_reach = std::sqrt(f.A * h);
  if (ramps && f.J * h * h < v_reach * v_reach * v_reach) v_reach = std::cbrt(f.J * h * h);
  const double v_ramp = ramps ? std::max(f.a0 * f.a0, f.af * f.af) / (2.0 * f.J) : 0.0;
  const double v_scale = std::max({v_reach, std::abs(f.v0), std::abs(f.vf), v_ramp, 1e-300});
  const double a_scale =
      std::max({ramps ? std::min(f.A, std::sqrt(f.J * v_scale)) : f.A, std::abs(f.a0), std::abs(f.af), 1e-300});
  const double t_scale = std::max(a_scale / f.J, v_scale / a_scale);
  return {1e-12 * t_scale, 1e-9 * std::max(std::abs(f.h), v_scale * t_scale), 1e-9 * v_scale, 1e-9 * a_scale};
}

// The end position's tolerance for a motion that travels at most `travel` (the integral of |v| over it, bounded
// above): the problem's, but no more than 1e-9 of the larger of that travel and the displacement. The problem's scale
// covers the changes of velocity its boundary states may need (1e-9 V^2 / A), and a candidate that travels less must
// be held to its own: under V = 425, A = 0.43 a zero-length candidate was accepted 1.4e-4 short of the goal, where
// cruising at V for 3.4e-7 s reaches it exactly.
double position_tolerance(const Frame& f, const Tolerance& tol, double travel) {
  return std::min(tol.position, 1e-9 * std::max(std::abs(f.h), travel));
}

// |v| where the acceleration of a phase of constant jerk from s crosses zero inside it (the velocity's extremum), or 0.
double interior_peak_speed(const MotionState& s, double t, double jerk) {
  if (jerk == 0.0) return 0.0;
  const double tz = -s.acceleration / jerk;
  return tz > 0.0 && tz < t ? std::abs(advanced(s, tz, jerk).velocity) : 0.0;
}

// Collects the valid candidates: the fastest, and every valid duration (the ends of the blocked intervals).
struct Collector {
  static constexpr int kMaxDurations = JointTiming::kMaxSolutions;
  Collector() {}  // not an aggregate: the arrays below stay uninitialised (only the first duration_count are read)
  Candidate best;
  double best_dir = 1.0;
  bool found = false;
  std::array<double, kMaxDurations> durations;  // of every valid candidate, with its candidate and frame
  std::array<Candidate, kMaxDurations> candidates;
  std::array<double, kMaxDurations> dirs;
  int duration_count = 0;

  void clear() {
    found = false;
    duration_count = 0;
  }

  void record(const Candidate& c, double dir) {
    if (duration_count < kMaxDurations) {
      durations[duration_count] = c.duration;
      candidates[duration_count] = c;
      dirs[duration_count++] = dir;
    }
    if (!found || c.duration < best.duration) {
      best = c;
      best_dir = dir;
      found = true;
    }
  }
};

// Integrates the candidate and keeps it when every duration is non-negative, the final state is the target and
// |v| <= V, |a| <= A hold at every extremum (v at each zero of the acceleration inside a ramp, a at the phase ends).
// Returns the end position's miss where only that failed (a root from rounded coefficients may lie that far off,
// consider_root below), else NaN.
double consider(Candidate c, const Frame& f, const Tolerance& tol, Collector& out) {
  constexpr double kNotAMiss = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < c.count; ++k) {
    auto& [t, jerk] = c.phase[k];
    if (!(t >= -tol.time)) return kNotAMiss;  // also rejects NaN
    t = std::max(t, 0.0);
  }
  c.duration = 0.0;
  double travel = 0.0;  // sum of duration x peak |v| over the phases
  MotionState s{0.0, f.v0, f.a0};
  for (int k = 0; k < c.count; ++k) {
    const auto [t, jerk] = c.phase[k];
    c.duration += t;
    const double inside = interior_peak_speed(s, t, jerk), start_speed = std::abs(s.velocity);
    if (inside > f.V + tol.velocity) return kNotAMiss;
    s = advanced(s, t, jerk);
    if (std::abs(s.velocity) > f.V + tol.velocity || std::abs(s.acceleration) > f.A + tol.acceleration) {
      return kNotAMiss;
    }
    travel += t * std::max({start_speed, inside, std::abs(s.velocity)});
  }
  if (std::abs(s.velocity - f.vf) > tol.velocity || std::abs(s.acceleration - f.af) > tol.acceleration) {
    return kNotAMiss;
  }
  if (std::abs(s.position - f.h) > position_tolerance(f, tol, travel)) return s.position - f.h;
  out.record(c, f.dir);
  return 0.0;
}

// Considers the candidate of a quartic family at the root t of its ramp, `candidate(t)` building it. The quartic's
// coefficients are rounded sums of terms far larger than the displacement in some problems, and its root can then
// miss the end position by more than the verification allows (a random 6-joint case: 5.1e-9 against 3.2e-9, the
// only valid family of that joint): where only the position failed, by less than 1e7 times the problem's position
// tolerance, the root is refined by up to two secant steps on the integrated end position and considered again (1e4
// lost a reversal between equal velocities under J = 0.0185: a root 3e-3 s off, 0.054 rad short in 391 rad of travel;
// only valid candidates are kept, so a wider window can only find more).
//
// A root within rounding below `shortest`, where a ramp at an end of the profile vanishes, gives that ramp a negative
// duration, which consider() takes as zero, leaving the end acceleration off by J times the root's error: where
// nothing else was accepted the candidate is tried on that ramp's end, t = shortest (a reversal from -173 to
// 173 rad/s at zero displacement under A = 0.0032, J = 91 found no profile: 5e-11 off where 3e-12 is allowed).
template <typename Build>
void consider_root(const Build& candidate, double t, double shortest, const Frame& f, const Tolerance& tol,
                   Collector& out) {
  const double root = t;
  double miss = consider(candidate(t), f, tol, out);  // 0 once a candidate is kept: the refinement stops there
  for (int step = 0; step < 2 && miss != 0.0 && std::abs(miss) < 1e7 * tol.position; ++step) {
    const double dt = 1e-7 * std::max(t, 1e3 * tol.time);
    const double slope = (end_of(candidate(t + dt), f.v0, f.a0).position - f.h - miss) / dt;
    if (!(slope != 0.0)) break;
    t -= miss / slope;
    miss = consider(candidate(t), f, tol, out);
  }
  if (miss != 0.0 && root < shortest) consider(candidate(shortest), f, tol, out);
}

// Real roots in [lo, hi] of the monic quartic t^4 + c3 t^3 + c2 t^2 + c1 t + c0.
struct Roots {
  std::array<double, 4> value{};
  int count = 0;
  const double* begin() const { return value.data(); }
  const double* end() const { return value.data() + count; }
};

Roots quartic_roots(double c0, double c1, double c2, double c3, double lo, double hi) {
  Roots r;
  r.count = polynomial::real_roots_quartic({c0, c1, c2, c3, 1.0}, lo, hi, r.value);
  return r;
}

// The upper end of a search for a ramp's duration: the whole acceleration range, or (A infinite) a bound on the
// quartic's roots (Cauchy).
double ramp_bound(const Frame& f, double c0, double c1, double c2, double c3) {
  if (std::isfinite(f.A)) return 2.0 * f.A / f.J * (1.0 + 1e-12);
  return 1.0 + std::max({std::abs(c0), std::abs(c1), std::abs(c2), std::abs(c3)});
}

// VEL: a pulse up to v = V at a = 0 (a0 -> p -> 0, p = A with a hold when A is reached), the cruise, a pulse down
// (0 -> m -> af, m = -A with a hold): every phase in closed form, the cruise from the displacement.
void velocity_limited(const Frame& f, const Tolerance& tol, Collector& out) {
  if (!std::isfinite(f.V)) return;
  const double p2 = f.J * (f.V - f.v0) + f.a0 * f.a0 / 2.0;
  const double m2 = f.J * (f.V - f.vf) + f.af * f.af / 2.0;
  if (p2 < 0.0 || m2 < 0.0) return;
  // A boundary state on the limit (its velocity runs on to V within rounding) keeps its acceleration: p >= a0.
  double p = std::max(std::sqrt(p2), f.a0), hold0 = 0.0;
  if (p > f.A) {
    p = f.A;
    hold0 = (f.V - f.v0 - (2.0 * f.A * f.A - f.a0 * f.a0) / (2.0 * f.J)) / f.A;
  }
  double m = std::min(-std::sqrt(m2), f.af), hold1 = 0.0;
  if (-m > f.A) {
    m = -f.A;
    hold1 = (f.V - f.vf - (2.0 * f.A * f.A - f.af * f.af) / (2.0 * f.J)) / f.A;
  }
  Candidate c;
  c.add((p - f.a0) / f.J, f.J);
  c.add(hold0, 0.0);
  c.add(p / f.J, -f.J);
  c.add(0.0, 0.0);  // the cruise, set below
  c.add(-m / f.J, -f.J);
  c.add(hold1, 0.0);
  c.add((f.af - m) / f.J, f.J);
  // The pulses never run slower than the lowest of the boundary velocities and the dips below them where a boundary
  // acceleration first ramps away from the pulse (v - a^2 / (2 J)): where even that covers more than h the cruise is
  // negative, and consider() would refuse it (the mirrored frame's usual case); the pulses are not integrated then.
  const double lowest = std::min(f.a0 < 0.0 ? f.v0 - f.a0 * f.a0 / (2.0 * f.J) : f.v0,
                                 f.af > 0.0 ? f.vf - f.af * f.af / (2.0 * f.J) : f.vf);
  const double covered = lowest * c.duration;
  if (f.h - covered < -f.V * tol.time - 1e-12 * (std::abs(f.h) + std::abs(covered))) return;
  c.phase[3][0] = (f.h - end_of(c, f.v0, f.a0).position) / f.V;
  consider(c, f, tol, out);
}

// ACC0_ACC1: a0 -> A (hold t1) -> -A (hold t5) -> af. The final velocity fixes t1 = (R + A t5) / A, and the
// displacement is then a quadratic in t5.
void both_acceleration_limits(const Frame& f, const Tolerance& tol, Collector& out) {
  if (!std::isfinite(f.A)) return;
  const double A = f.A, J = f.J, v0 = f.v0, a0 = f.a0, af = f.af, h = f.h;
  const double R = f.vf - v0 + (a0 * a0 - af * af) / (2.0 * J);
  const double b = (3.0 * A * A + 2.0 * J * R + 2.0 * J * v0 - a0 * a0) / J;
  const double c0 = -(-12.0 * (A * A * A * A) - 21.0 * A * A * J * R - 24.0 * A * A * J * v0 + 12.0 * A * A * a0 * a0 +
                      6.0 * A * J * J * h - 6.0 * A * J * R * af + 6.0 * A * J * a0 * v0 - 6.0 * A * J * af * v0 -
                      2.0 * A * a0 * a0 * a0 + 3.0 * A * a0 * a0 * af - A * af * af * af - 3.0 * J * J * R * R -
                      6.0 * J * J * R * v0 + 3.0 * J * R * a0 * a0) /
                    (6.0 * A * J * J);
  const double disc = b * b - 4.0 * A * c0;
  if (disc < 0.0) return;
  const double root = std::sqrt(disc);
  for (const double t5 : {(-b + root) / (2.0 * A), (-b - root) / (2.0 * A)}) {
    Candidate c;
    c.add((A - a0) / J, J);
    c.add((R + A * t5) / A, 0.0);
    c.add(2.0 * A / J, -J);
    c.add(t5, 0.0);
    c.add((af + A) / J, J);
    consider(c, f, tol, out);
  }
}

// The range of a quartic family's middle ramp outside which consider() rejects every candidate, from the phase
// durations and limits alone: the quartic is solved only there, and not at all where the range is empty (98 % of
// the calls on random states: consider() keeps a solution in about 2 % of them). Every inequality is relaxed by
// consider()'s own tolerances and the range widened by 1e-6 of the ramp scale A / J, so that no solution it would
// accept is skipped; the results are bitwise those of solving every family on the whole range.
struct RampRange {
  double lo, hi;  // [s]; empty when !(lo <= hi)
  bool empty() const { return !(lo <= hi); }
  static RampRange none() { return {1.0, 0.0}; }
};

// The hull of the levels x in [low, -s] u [s, high] (s >= 0), empty when both pieces are.
RampRange hull_outside(double low, double high, double s) {
  const bool lower = low <= -s, upper = s <= high;
  if (!lower && !upper) return RampRange::none();
  return {lower ? low : s, upper ? high : -s};
}

// K = J (vf - v0) + (a0^2 - af^2) / 2: what the final velocity leaves to the middle of the profile (p^2 - m^2 for
// NONE, J A t1 + A^2 - m^2 for ACC0).
double middle_velocity_term(const Frame& f) { return f.J * (f.vf - f.v0) + (f.a0 * f.a0 - f.af * f.af) / 2.0; }

// ACC0 (a0 -> A, hold t1, -> m -> af, ramp t = (A - m) / J): m <= af (the last ramp) and m >= -A; the hold
// t1 = (K + m^2 - A^2) / (J A) >= 0, so |m| >= s = sqrt(A^2 - K); below zero the velocity peaks at
// vf + (m^2 - af^2 / 2) / J <= V. ACC1 (a0 -> p -> -A, hold t5, -> af, ramp t = (p + A) / J) is its mirror:
// p >= a0, p <= A, t5 = (p^2 - A^2 - K) / (J A) >= 0, above zero the peak v0 + (p^2 - a0^2 / 2) / J <= V.
RampRange acceleration_limit_range(const Frame& f, const Tolerance& tol, bool first) {
  const double J = f.J, A = f.A, K = middle_velocity_term(f);
  const double slack = J * tol.time + 2.0 * tol.acceleration;
  const double s2 = A * A + (first ? -K : K) - J * A * tol.time;
  const double s = s2 > 0.0 ? std::sqrt(s2) : 0.0;
  const double peak2 = first ? J * (f.V + 2.0 * tol.velocity - f.vf) + f.af * f.af / 2.0
                             : J * (f.V + 2.0 * tol.velocity - f.v0) + f.a0 * f.a0 / 2.0;  // inf where V is
  const double deepest = std::min(A + slack, std::sqrt(std::max(peak2, 0.0)));
  const double widen = tol.time + 1e-6 * A / J;
  if (first) {  // the level m
    const RampRange m = hull_outside(-deepest, f.af + slack, s);
    return m.empty() ? m : RampRange{(A - m.hi) / J - widen, (A - m.lo) / J + widen};
  }
  const RampRange p = hull_outside(f.a0 - slack, deepest, s);  // the level p
  return p.empty() ? p : RampRange{(p.lo + A) / J - widen, (p.hi + A) / J + widen};
}

// NONE (a0 -> p -> m -> af, u = J t = p - m, p + m = K / u): p >= a0 and m <= af exclude the u between the roots of
// u^2 - 2 a0 u + K and of u^2 + 2 af u - K; p <= A and m >= -A keep u between the roots of u^2 - 2 A u + K and of
// u^2 - 2 A u - K (so |K| <= A^2).
RampRange no_limit_range(const Frame& f, const Tolerance& tol) {
  const double J = f.J, K = middle_velocity_term(f);
  const double slack = J * tol.time + 2.0 * tol.acceleration;
  double lo = std::max(0.0, f.a0 - f.af - 2.0 * slack), hi = kInfinity;
  if (std::isfinite(f.A)) {
    const double A = f.A + slack;
    for (const double k : {K, -K}) {  // u^2 - 2 A u + k <= 0
      const double d = A * A - k;
      if (d < 0.0) return RampRange::none();
      const double root = std::sqrt(d);
      lo = std::max(lo, k / (A + root));  // A - root without cancellation
      hi = std::min(hi, A + root);
    }
  }
  // The excluded gaps (centre -+ sqrt(centre^2 - k)) of u^2 - 2 centre u + k >= 0, applied twice (one may move an
  // end into the other).
  const std::array<std::array<double, 2>, 2> gaps{{{f.a0 - slack, K}, {-(f.af + slack), -K}}};
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& [centre, k] : gaps) {
      const double d = centre * centre - k;
      if (d <= 0.0) continue;
      const double root = std::sqrt(d), g0 = centre - root, g1 = centre + root;
      if (lo > g0 && lo < g1) lo = g1;
      if (hi > g0 && hi < g1) hi = g0;
    }
  }
  if (!(lo <= hi)) return RampRange::none();
  const double widen = tol.time + 1e-6 * (std::isfinite(f.A) ? f.A : hi) / J;
  return {lo / J - widen, hi / J + widen};
}

// At the shortest middle ramp of ACC0 or ACC1 (the ramp at the profile's end vanishing) the displacement's quartic
// t^4 + c3 t^3 + c2 t^2 + c0 has a double root where the profile holds the limit to the end, and rounding of its
// coefficients can make that a complex pair: from a0 = A - 6.2e-7 to af = A at the limit throughout, c0 came out
// 1.5e-21 where 0 is exact, and no profile was found. Where the family kept nothing from its roots and the quartic
// there is within rounding of zero (it is the end position's miss times 2 A / J^2), the candidate there is
// considered too (only a verified one is kept).
template <typename Build>
void consider_range_end(const Build& candidate, double shortest, const RampRange& range, int kept,
                        const std::array<double, 3>& c0_c2_c3, const Frame& f, const Tolerance& tol, Collector& out) {
  if (out.duration_count != kept || !(shortest >= range.lo && shortest <= range.hi)) return;
  const auto [c0, c2, c3] = c0_c2_c3;
  const double quartic = ((shortest + c3) * shortest + c2) * shortest * shortest + c0;
  if (std::abs(quartic) * f.J * f.J / (2.0 * f.A) <= 1e3 * tol.position) consider(candidate(shortest), f, tol, out);
}

// ACC0: a0 -> A (hold t1) -> m -> af with the middle ramp t = (A - m) / J; the final velocity fixes t1, and the
// displacement is the quartic below (times 12 J^4; derived by integrating the phases).
void first_acceleration_limit(const Frame& f, const Tolerance& tol, Collector& out) {
  if (!std::isfinite(f.A)) return;
  const RampRange range = acceleration_limit_range(f, tol, true);
  if (range.empty()) return;
  const double A = f.A, J = f.J, v0 = f.v0, vf = f.vf, a0 = f.a0, af = f.af, h = f.h;
  const double e = 12 * A * A * J * v0 - 12 * A * A * J * vf - 6 * A * A * a0 * a0 + 6 * A * A * af * af -
                   24 * A * J * J * h - 24 * A * J * a0 * v0 + 24 * A * J * af * vf + 8 * A * (a0 * a0 * a0) -
                   8 * A * (af * af * af) - 12 * J * J * v0 * v0 + 12 * J * J * vf * vf + 12 * J * a0 * a0 * v0 -
                   12 * J * af * af * vf - 3 * (a0 * a0 * a0 * a0) + 3 * (af * af * af * af);
  const double c3 = -2.0 * A / J, c2 = (A * A + 2.0 * J * vf - af * af) / (J * J), c0 = e / (12.0 * (J * J * J * J));
  const double lo = std::max((A - af) / J - tol.time, range.lo);
  const auto candidate = [&](double t) {
    const double m = A - J * t;
    Candidate c;
    c.add((A - a0) / J, J);
    c.add((vf - v0 + (a0 * a0 - af * af) / (2.0 * J) + (m * m - A * A) / J) / A, 0.0);
    c.add(t, -J);
    c.add((af - m) / J, J);
    return c;
  };
  const int kept = out.duration_count;
  for (const double t : quartic_roots(c0, 0.0, c2, c3, lo, std::min(ramp_bound(f, c0, 0.0, c2, c3), range.hi))) {
    consider_root(candidate, t, (A - af) / J, f, tol, out);  // the last ramp vanishes at (A - af) / J
  }
  consider_range_end(candidate, (A - af) / J, range, kept, {c0, c2, c3}, f, tol, out);
}

// ACC1: a0 -> p -> -A (hold t5) -> af with the middle ramp t = (p + A) / J; the mirror of ACC0.
void second_acceleration_limit(const Frame& f, const Tolerance& tol, Collector& out) {
  if (!std::isfinite(f.A)) return;
  const RampRange range = acceleration_limit_range(f, tol, false);
  if (range.empty()) return;
  const double A = f.A, J = f.J, v0 = f.v0, vf = f.vf, a0 = f.a0, af = f.af, h = f.h;
  const double e = -12 * A * A * J * v0 + 12 * A * A * J * vf + 6 * A * A * a0 * a0 - 6 * A * A * af * af -
                   24 * A * J * J * h - 24 * A * J * a0 * v0 + 24 * A * J * af * vf + 8 * A * (a0 * a0 * a0) -
                   8 * A * (af * af * af) + 12 * J * J * v0 * v0 - 12 * J * J * vf * vf - 12 * J * a0 * a0 * v0 +
                   12 * J * af * af * vf + 3 * (a0 * a0 * a0 * a0) - 3 * (af * af * af * af);
  const double c3 = -2.0 * A / J, c2 = (A * A + 2.0 * J * v0 - a0 * a0) / (J * J), c0 = e / (12.0 * (J * J * J * J));
  const double lo = std::max((a0 + A) / J - tol.time, range.lo);
  const auto candidate = [&](double t) {
    const double p = J * t - A;
    Candidate c;
    c.add((p - a0) / J, J);
    c.add(t, -J);
    c.add((v0 - vf + (af * af - a0 * a0) / (2.0 * J) + (p * p - A * A) / J) / A, 0.0);
    c.add((af + A) / J, J);
    return c;
  };
  const int kept = out.duration_count;
  for (const double t : quartic_roots(c0, 0.0, c2, c3, lo, std::min(ramp_bound(f, c0, 0.0, c2, c3), range.hi))) {
    consider_root(candidate, t, (a0 + A) / J, f, tol, out);  // the first ramp vanishes at (a0 + A) / J
  }
  consider_range_end(candidate, (a0 + A) / J, range, kept, {c0, c2, c3}, f, tol, out);
}

// a0 -> p -> m -> af in three ramps at +J, -J, +J, the middle one of length t: the final velocity fixes the levels,
// p + m = K / (J t) with K = middle_velocity_term(f), and p - m = J t.
Candidate three_ramps(const Frame& f, double t) {
  const double J = f.J, K = middle_velocity_term(f);
  const double p = (J * t + K / (J * t)) / 2.0, m = (K / (J * t) - J * t) / 2.0;
  Candidate c;
  c.add((p - f.a0) / J, J);
  c.add(t, -J);
  c.add((f.af - m) / J, J);
  return c;
}

// NONE: a0 -> p -> m -> af with no limit reached. With the middle ramp t = (p - m) / J the final velocity gives
// p + m = K / (J t), K = J (vf - v0) + (a0^2 - af^2) / 2, and the displacement the quartic below (times 3 J^4).
void no_limit(const Frame& f, const Tolerance& tol, Collector& out) {
  const RampRange range = no_limit_range(f, tol);
  const double J = f.J, v0 = f.v0, a0 = f.a0, af = f.af, h = f.h;
  const double K = middle_velocity_term(f);
  const double c2 = 4.0 * (2.0 * J * v0 + K - a0 * a0) / (J * J);
  const double c1 = -2.0 *
                    (6 * J * J * h + 6 * J * a0 * v0 - 6 * J * af * v0 - 6 * K * af - 2 * (a0 * a0 * a0) +
                     3 * a0 * a0 * af - (af * af * af)) /
                    (3.0 * (J * J * J));
  const double c0 = -K * K / (J * J * J * J);
  const double lo = std::max({0.0, (a0 - af) / J, range.lo}), hi = std::min(ramp_bound(f, c0, c1, c2, 0.0), range.hi);
  const auto candidate = [&](double t) { return three_ramps(f, t); };
  for (const double t : range.empty() ? Roots{} : quartic_roots(c0, c1, c2, 0.0, lo, hi)) {
    if (!(t > 0.0)) continue;  // t = 0 is the single ramp, below
    consider_root(candidate, t, -kInfinity, f, tol, out);
  }
  Candidate ramp;  // a0 -> af in one ramp (K = 0)
  ramp.add((af - a0) / J, J);
  consider(ramp, f, tol, out);
}

// ---------------------------------------------------------------------------------------------------------------
// Infinite jerk: the time-optimal trapezoid from (q0, v0) to (q1, v1) (accelerations jump). In the frame: +A up to
// the peak velocity u (u^2 = A h + (v0^2 + vf^2) / 2), a cruise at V when u > V, -A down to vf.
void trapezoid(const Frame& f, const Tolerance& tol, Collector& out) {
  const double A = f.A, V = f.V;
  const double u2 = A * f.h + (f.v0 * f.v0 + f.vf * f.vf) / 2.0;
  if (u2 < 0.0) return;
  const double u = std::min(std::sqrt(u2), V);
  Candidate c;
  c.add((u - f.v0) / A, A);  // in this family the "jerk" slot holds the acceleration of the phase
  const double d0 = (u * u - f.v0 * f.v0) / (2.0 * A), d1 = (u * u - f.vf * f.vf) / (2.0 * A);
  c.add(u < V ? 0.0 : (f.h - d0 - d1) / V, 0.0);
  c.add((u - f.vf) / A, -A);
  double x = 0.0, v = f.v0, travel = 0.0;
  for (int k = 0; k < c.count; ++k) {
    const auto [t, a] = c.phase[k];
    if (!(t >= -tol.time)) return;
    const double dt = std::max(t, 0.0);
    x += dt * (v + a * dt / 2.0);
    travel += dt * std::max(std::abs(v), std::abs(v + a * dt));  // |v| is largest at an end of a constant a
    v += a * dt;
  }
  if (std::abs(x - f.h) > position_tolerance(f, tol, travel) || std::abs(v - f.vf) > tol.velocity) return;
  out.record(c, f.dir);
}

void collect(const Frame& f, const Tolerance& tol, Collector& out) {
  if (!std::isfinite(f.J)) {
    trapezoid(f, tol, out);
    return;
  }
  velocity_limited(f, tol, out);
  both_acceleration_limits(f, tol, out);
  first_acceleration_limit(f, tol, out);
  second_acceleration_limit(f, tol, out);
  no_limit(f, tol, out);
}

// ---------------------------------------------------------------------------------------------------------------
// Limits and boundary states.

// 12 digits for the user's own values; a defect report gives all 17, so that its input reproduces it.
std::string number(double x, int digits = 12) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

void check_limits(const MotionLimits& l) {
  for (const auto& [name, value] : {std::pair{"velocity", l.velocity}, std::pair{"acceleration", l.acceleration},
                                    std::pair{"jerk", l.jerk}}) {
    if (!(value > 0.0)) throw InvalidInput(std::string(name) + " limit " + number(value) + " must be positive");
  }
  if (!std::isfinite(l.jerk) && !std::isfinite(l.acceleration)) {
    throw InvalidInput("a motion needs a finite acceleration or jerk limit, got both infinite");
  }
}

void check_state(const MotionState& s, const char* which) {
  for (const auto& [name, value] : {std::pair{"position", s.position}, std::pair{"velocity", s.velocity},
                                    std::pair{"acceleration", s.acceleration}}) {
    if (!std::isfinite(value)) {
      throw InvalidInput(std::string(which) + " " + name + " " + number(value) + " is not finite");
    }
  }
}

// A target must be reachable within the limits: |v1| <= V, |a1| <= A, and reaching a1 at full jerk from a = 0 must
// not have needed a velocity beyond V (v1 - a1 |a1| / (2 J) within [-V, V], up to 1e-12 relative).
void check_target(const MotionState& to, const MotionLimits& l) {
  if (std::abs(to.velocity) > l.velocity) {
    throw InvalidInput("goal velocity " + number(to.velocity) + " exceeds the velocity limit " + number(l.velocity));
  }
  if (std::isfinite(l.jerk) && std::abs(to.acceleration) > l.acceleration) {
    throw InvalidInput("goal acceleration " + number(to.acceleration) + " exceeds the acceleration limit " +
                       number(l.acceleration));
  }
  if (!std::isfinite(l.jerk)) return;
  const double before = to.velocity - to.acceleration * std::abs(to.acceleration) / (2.0 * l.jerk);
  if (std::abs(before) > l.velocity * (1.0 + 1e-12)) {
    throw InvalidInput("goal acceleration " + number(to.acceleration) + " at velocity " + number(to.velocity) +
                       " can only be reached from velocity " + number(before) + ", beyond the velocity limit " +
                       number(l.velocity));
  }
}

double overshoot(const MotionState& s, double jerk) { return velocity_overshoot(s.velocity, s.acceleration, jerk); }

// Brakes a start state beyond the limits (sign +1: beyond on the positive side): full jerk -J until the velocity
// is back at V, holding -A where the acceleration limit is reached. From a ramp from a to a' at jerk -J,
// v' = v + (a^2 - a'^2) / (2 J), so v' = V at a' = -sqrt(a^2 + 2 J (v - V)).
void brake_side(JointMotion& motion, double sign, const MotionLimits& l) {
  const double V = l.velocity, A = l.acceleration, J = l.jerk;
  const double v = sign * motion.end().velocity, a = sign * motion.end().acceleration;
  if (!std::isfinite(J)) {
    motion.append_from((v - V) / A, -sign * A, 0.0);
    return;
  }
  const double target = std::sqrt(a * a + 2.0 * J * (v - V));
  if (target <= A) {
    motion.append((a + target) / J, -sign * J);
    return;
  }
  motion.append((a + A) / J, -sign * J);
  motion.append((sign * motion.end().velocity - V) / A, 0.0);
}

void brake(JointMotion& motion, const MotionLimits& l) {
  const double A = l.acceleration, J = l.jerk, V = l.velocity;
  const MotionState s = motion.start();
  if (std::isfinite(J) && std::abs(s.acceleration) > A) {
    const double sign = s.acceleration > 0.0 ? 1.0 : -1.0;
    motion.append((std::abs(s.acceleration) - A) / J, -sign * J);
  }
  const MotionState e = motion.end();
  const double w = overshoot(e, J);
  if (e.velocity > V || (e.acceleration > 0.0 && w > V)) {
    brake_side(motion, 1.0, l);
  } else if (e.velocity < -V || (e.acceleration < 0.0 && w < -V)) {
    brake_side(motion, -1.0, l);
  }
  if (!std::isfinite(J)) {
    motion.mark_brake_end();
    return;
  }
  const MotionState b = motion.end();
  const double after = overshoot(b, J);
  if (std::abs(after) > V * (1.0 + 1e-9)) {
    throw InvalidInput("start velocity " + number(s.velocity) + " with acceleration " + number(s.acceleration) +
                       " cannot be braked into the limits: braked to velocity " + number(b.velocity) +
                       " at acceleration " + number(b.acceleration) + ", it still runs on to " + number(after) +
                       " beyond the velocity limit " + number(V));
  }
  motion.mark_brake_end();
}

// The motion of a candidate found in the frame of direction `dir`, after the brake.
JointMotion realised(const JointMotion& braked, const Candidate& c, double dir, const MotionLimits& l) {
  JointMotion motion = braked;
  for (int k = 0; k < c.count; ++k) {
    const auto [t, jerk] = c.phase[k];
    if (std::isfinite(l.jerk)) {
      motion.append(t, dir * jerk);
    } else {
      motion.append_from(t, dir * jerk, 0.0);
    }
  }
  return motion;
}

Frame frame_of(const MotionState& from, const MotionState& to, const MotionLimits& l) {
  return {to.position - from.position, from.velocity, from.acceleration, to.velocity, to.acceleration,
          l.velocity, l.acceleration, l.jerk, 1.0};
}

struct Solved {
  JointMotion braked;
  Collector collector;
};

// The limits and boundary states checked, and the start braked into the limits (which throws where it cannot be).
JointMotion checked_and_braked(const MotionState& from, const MotionState& to, const MotionLimits& l) {
  check_limits(l);
  check_state(from, "start");
  check_state(to, "goal");
  check_target(to, l);
  JointMotion braked(from);
  brake(braked, l);
  return braked;
}

// The profile reaching V in either frame, where one is valid clear of the structures it shares a duration with: a
// cruise (phase 3) and both pulses longer than 1e-6 of the motion. Then it is the optimum, and the other families
// need not be solved (their quartics are most of a solve). Measured, not proven: in 12M random cases of any scale no
// family beat a valid VEL profile by more than 1e-9 of its duration; some beat it by rounding (3,510 of 2M), all
// with a pulse or the cruise of no length (a joint held at V), which the margin sends to the full enumeration, so
// the result is the enumeration's bit for bit (26M random cases; a test compares them).
bool clear_velocity_limited(const Frame& f, const Tolerance& tol, Collector& out) {
  velocity_limited(f, tol, out);
  velocity_limited(mirrored(f), tol, out);
  if (!out.found) return false;
  const Candidate& c = out.best;
  const double clear = 1e-6 * c.duration;
  return c.phase[3][0] > clear && c.phase[0][0] + c.phase[1][0] + c.phase[2][0] > clear &&
         c.phase[4][0] + c.phase[5][0] + c.phase[6][0] > clear;
}

// Every family in both frames; with `fastest_only` (the optimum alone, not the other solutions a plan needs) first
// the clear velocity-limited profile, when there is one.
Solved solve(const MotionState& from, const MotionState& to, const MotionLimits& l, bool fastest_only = false) {
  Solved s{checked_and_braked(from, to, l), {}};
  const Frame f = frame_of(s.braked.end(), to, l);
  const Tolerance tol = tolerance_of(f);  // of magnitudes only: the mirrored frame's are the same
  if (fastest_only && std::isfinite(f.J)) {
    if (clear_velocity_limited(f, tol, s.collector)) return s;
    s.collector.clear();
  }
  collect(f, tol, s.collector);
  collect(mirrored(f), tol, s.collector);
  if (!s.collector.found) {
    // Every family was tried; reaching here means a case the enumeration misses, which is a defect to report.
    const auto exact = [](double x) { return number(x, 17); };
    throw std::logic_error("jerk-limited motion: no profile found from (" + exact(from.position) + ", " +
                           exact(from.velocity) + ", " + exact(from.acceleration) + ") to (" + exact(to.position) +
                           ", " + exact(to.velocity) + ", " + exact(to.acceleration) + ") under V " +
                           exact(l.velocity) + ", A " + exact(l.acceleration) + ", J " + exact(l.jerk));
  }
  return s;
}

// ---------------------------------------------------------------------------------------------------------------
// Fixed-duration families beyond the cruise family, for durations just above the optimum where the motion cannot
// pass through a = 0 to cruise at a lower speed: each has one free level x (an acceleration) once T and the final
// velocity fix the rest in closed form (a root of a quadratic, on either branch); the displacement is matched by
// scanning x and bisecting the sign changes of the miss. In the frame (first jerk +J):
//
//   four ramps        a0 -> p -> m -> n -> af at +J, -J, +J, -J; x = m; T fixes n = S - p + m (S = (J T + a0 + af)
//                     / 2), the velocity p^2 - m^2 + n^2 = Q = J (vf - v0) + (a0^2 + af^2) / 2
//   four ramps, held  the same with the trough held at m = -A; x = p; n^2 + 2 A n + p^2 + 2 A p - A W - A^2 - Q = 0,
//                     W = J T + a0 + af - 2 A, the hold (W - 2 p - 2 n) / J
//   trough hold       a0 -> p -> m, held at m, -> af at +J, -J, +J; x = m; hold h = T - (2 p - a0 - 2 m + af) / J,
//                     p = m +- sqrt(a0^2 / 2 - af^2 / 2 - J m T - m (a0 - af) + J (vf - v0))
//   peak hold         a0 -> p, held at p, -> m -> af; x = p; the same h, m = p +- sqrt(p^2 + D),
//                     D = -p^2 - a0^2 / 2 + af^2 / 2 + J p T + p (a0 - af) - J (vf - v0)
//   cruise, end hold  the fastest change to (V, 0), a cruise, 0 -> m, held at m, -> af; x = m;
//                     h = (vf - V + m^2 / J - af^2 / (2 J)) / m, the cruise what T leaves
//   cruise, start     a0 -> p, held at p, -> 0 reaching V, a cruise, the fastest change to (vf, af); x = p;
//     hold            h = (V - v0 - (2 p^2 - a0^2) / (2 J)) / p
//   limit, then       a0 -> A, held h1, -> m, held h2, -> af at +J, -J, +J; x = m; h1 + h2 = R (what T leaves the
//     trough hold     ramps), A h1 + m h2 = K (what vf - v0 leaves them): h2 = (K - A R) / (m - A)
//   peak hold, then   a0 -> p, held h1, -> -A, held h2, -> af; x = p; p h1 - A h2 = K, h2 = (p R - K) / (p + A)
//     limit
//
// The holds at a free level are what a duration between the optimum and a cruise needs (a gentler deceleration
// after cruising at V, say; a deeper dip before a goal at a = A, held there from a0 = -2.1: 3.5e-9 s above that
// optimum, found by the last two alone). consider() verifies every result.
enum class Family {
  four_ramps,
  four_ramps_held,
  trough_hold,
  peak_hold,
  cruise_end_hold,
  cruise_start_hold,
  limit_then_trough_hold,
  peak_hold_then_limit
};

// The acceleration levels a joint's time optimum passes (its phases' start accelerations and its end). For a
// duration just above the optimum a family's solution lies near one of them, in a window of the free level that
// shrinks with T - T*: 3.5e-9 s above an optimum that dips 3.6e-4 below A before its goal at A, the window is far
// narrower than the scan's 1/64 of the range, so the scan samples these levels at geometric offsets too.
struct Levels {
  std::array<double, JointMotion::kMaxPhases + 1> value{};
  int count = 0;
};

Levels levels_of(const JointMotion& m) {
  Levels l;
  const auto add = [&l](double a) {
    if (std::find(l.value.begin(), l.value.begin() + l.count, a) == l.value.begin() + l.count) l.value[l.count++] = a;
  };
  for (const MotionPhase& p : m.phases()) add(p.start.acceleration);
  add(m.end().acceleration);
  return l;
}

// Candidates of the duration that keep every limit and end at the goal's velocity and acceleration, one short of the
// goal position and one beyond it, from any family: where no family meets the goal exactly, their convex
// combination does (every limit is convex in the jerk). From the min-time search: 3.5e-9 s above an optimum held at
// A up to a goal at A, a deeper dip before the goal ends 3.0e-9 beyond it and a longer hold at a0 1.5e-9 short,
// and no single family reaches it.
struct MissBracket {
  std::optional<Candidate> short_of, beyond;
  double short_dir = 1.0, beyond_dir = 1.0;
};

struct FixedDuration {
  const Frame& f;
  double T;
  Tolerance tol;
  Family family;
  const Levels& near;  // in the problem's frame: the scan samples around them (times f.dir)
  MissBracket& bracket;

  // Keeps c in the bracket where its side (of the goal, in the problem's own direction: the frame's miss times
  // f.dir) is still empty and it is valid but for its end position.
  void note(const Candidate& c, double miss_of_c) const {
    const bool short_of = f.dir * miss_of_c < 0.0;
    std::optional<Candidate>& side = short_of ? bracket.short_of : bracket.beyond;
    if (side) return;
    Collector unused;
    const double miss = consider(c, f, tol, unused);
    if (miss == 0.0 || std::isnan(miss)) return;  // exact (then solve() finds it too), or invalid
    side = c;
    (short_of ? bracket.short_dir : bracket.beyond_dir) = f.dir;
  }

  // The candidate for level x on root branch `branch`, or false where it has no real or non-negative phases.
  bool build(double x, double branch, Candidate& c) const {
    const double J = f.J, a0 = f.a0, af = f.af, A = f.A, V = f.V, dv = f.vf - f.v0;
    c = Candidate{};
    const auto root = [&](double disc, double& out, double centre) {
      if (disc < 0.0) return false;
      out = centre + branch * std::sqrt(disc);
      return true;
    };
    switch (family) {
      case Family::four_ramps: {
        const double m = x, S = (J * T + a0 + af) / 2.0, Q = J * dv + (a0 * a0 + af * af) / 2.0;
        double twice_p;
        if (!root(2.0 * m * m + 2.0 * Q - (S + m) * (S + m), twice_p, S + m)) return false;
        const double p = twice_p / 2.0, n = S - p + m;
        c.add((p - a0) / J, J), c.add((p - m) / J, -J), c.add((n - m) / J, J), c.add((n - af) / J, -J);
        break;
      }
      case Family::four_ramps_held: {
        const double p = x, m = -A, Q = J * dv + (a0 * a0 + af * af) / 2.0, W = J * T + a0 + af - 2.0 * A;
        double n;
        if (!root(A * A - (p * p + 2.0 * A * p - A * W - A * A - Q), n, -A)) return false;
        c.add((p - a0) / J, J), c.add((p - m) / J, -J), c.add((W - 2.0 * p - 2.0 * n) / J, 0.0);
        c.add((n - m) / J, J), c.add((n - af) / J, -J);
        break;
      }
      case Family::trough_hold: {
        const double m = x;
        double p;
        if (!root(a0 * a0 / 2.0 - af * af / 2.0 - J * m * T - m * (a0 - af) + J * dv, p, m)) return false;
        c.add((p - a0) / J, J), c.add((p - m) / J, -J), c.add(T - (2.0 * p - a0 - 2.0 * m + af) / J, 0.0);
        c.add((af - m) / J, J);
        break;
      }
      case Family::peak_hold: {
        const double p = x;
        double m;
        if (!root(-a0 * a0 / 2.0 + af * af / 2.0 + J * p * T + p * (a0 - af) - J * dv, m, p)) return false;
        c.add((p - a0) / J, J), c.add(T - (2.0 * p - a0 - 2.0 * m + af) / J, 0.0), c.add((p - m) / J, -J);
        c.add((af - m) / J, J);
        break;
      }
      case Family::limit_then_trough_hold:
      case Family::peak_hold_then_limit: {
        const bool limit_first = family == Family::limit_then_trough_hold;
        const double p = limit_first ? A : x, m = limit_first ? x : -A;  // the first and the second hold's levels
        if (!(p > m)) return false;
        const double ramps = (p - a0) / J + (p - m) / J + (af - m) / J;
        const double R = T - ramps, K = dv - (p * p - a0 * a0) / (2.0 * J) - (p * p - m * m) / (2.0 * J) -
                                        (af * af - m * m) / (2.0 * J);
        const double h2 = (K - p * R) / (m - p), h1 = R - h2;  // p h1 + m h2 = K, h1 + h2 = R
        c.add((p - a0) / J, J), c.add(h1, 0.0), c.add((p - m) / J, -J), c.add(h2, 0.0), c.add((af - m) / J, J);
        break;
      }
      case Family::cruise_end_hold:
      case Family::cruise_start_hold: {
        if (!std::isfinite(V) || branch < 0.0) return false;  // closed form: one branch
        const bool end_hold = family == Family::cruise_end_hold;
        // The part without a free hold: the fastest change between (V, 0) and its boundary state.
        const VelocityChange fixed = end_hold ? velocity_change(f.v0, a0, V, {V, A, J})
                                              : velocity_change(f.vf, -af, V, {V, A, J});
        const double level = x;
        if (end_hold ? !(level < 0.0) : !(level > 0.0)) return false;
        const double hold = end_hold ? (f.vf - V + level * level / J - af * af / (2.0 * J)) / level
                                     : (V - f.v0 - (2.0 * level * level - a0 * a0) / (2.0 * J)) / level;
        const double free_part = end_hold ? -level / J + hold + (af - level) / J : (level - a0) / J + hold + level / J;
        const double cruise = T - fixed.duration - free_part;
        if (end_hold) {
          for (const ConstantJerkPhase<double>& p : fixed.phases) c.add(p.duration, p.jerk);
          c.add(cruise, 0.0), c.add(-level / J, -J), c.add(hold, 0.0), c.add((af - level) / J, J);
        } else {
          c.add((level - a0) / J, J), c.add(hold, 0.0), c.add(level / J, -J), c.add(cruise, 0.0);
          for (int k = 2; k >= 0; --k) c.add(fixed.phases[k].duration, fixed.phases[k].jerk);
        }
        break;
      }
    }
    for (int k = 0; k < c.count; ++k) {
      if (!(c.phase[k][0] >= -tol.time)) return false;
    }
    return true;
  }

  double miss(const Candidate& c) const { return end_of(c, f.v0, f.a0).position - f.h; }

  // The range of the free level.
  std::array<double, 2> range() const {
    const double A = std::isfinite(f.A) ? f.A : std::abs(f.a0) + std::abs(f.af) + f.J * T;
    switch (family) {
      case Family::four_ramps: return {-A, std::min(f.a0, f.af)};
      case Family::four_ramps_held: return {std::max(f.a0, -A), A};
      case Family::limit_then_trough_hold: return {-A, std::min(f.af, A)};
      case Family::peak_hold_then_limit: return {std::max(f.a0, -A), A};
      case Family::trough_hold: return {-A, std::min(f.a0, f.af)};
      case Family::peak_hold: return {std::max(f.a0, f.af), A};
      case Family::cruise_end_hold: return {-A, std::min(0.0, f.af)};
      case Family::cruise_start_hold: return {std::max(0.0, f.a0), A};
    }
    return {0.0, -1.0};
  }

  // The free level's samples: 65 across its range, and each of `near` within it and 1e-1 ... 1e-8 of the range
  // either side, ascending.
  std::vector<double> samples(double low, double high) const {
    constexpr int kSamples = 64;
    std::vector<double> x;
    for (int k = 0; k <= kSamples; ++k) x.push_back(low + (high - low) * k / kSamples);
    for (int k = 0; k < near.count; ++k) {
      const double level = f.dir * near.value[k];
      double offset = 0.1 * (high - low);
      for (int e = 1; e <= 8; ++e, offset /= 10.0) {
        for (const double y : {level - offset, level + offset}) {
          if (y > low && y < high) x.push_back(y);
        }
      }
      if (level > low && level < high) x.push_back(level);
    }
    std::sort(x.begin(), x.end());
    return x;
  }

  std::optional<Candidate> solve() const {
    const auto [low, high] = range();
    if (!(low <= high)) return std::nullopt;
    for (const double branch : {1.0, -1.0}) {
      double previous_x = 0.0, previous_miss = 0.0;
      bool have_previous = false;
      for (const double x : samples(low, high)) {
        Candidate c;
        if (!build(x, branch, c)) {
          have_previous = false;
          continue;
        }
        const double e = miss(c);
        if (e != 0.0) note(c, e);
        if (have_previous && (e == 0.0 || (e > 0.0) != (previous_miss > 0.0))) {
          double lo = previous_x, hi = x;
          const bool rising = previous_miss < 0.0;
          for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            if (mid == lo || mid == hi) break;
            Candidate cm;
            if (!build(mid, branch, cm)) break;
            ((miss(cm) < 0.0) == rising ? lo : hi) = mid;
          }
          Candidate root;
          if (build(0.5 * (lo + hi), branch, root)) return root;
        }
        previous_x = x;
        previous_miss = e;
        have_previous = true;
      }
    }
    return std::nullopt;
  }
};

// The convex combination (1 - lambda) a + lambda b of two motions from the same start of the same duration: on the
// union of their breaks the jerk is the same combination, and so is the state at every time.
JointMotion blend(const JointMotion& a, const JointMotion& b, double lambda) {
  std::array<double, 2 * JointMotion::kMaxPhases + 2> breaks{};
  int n = 0;
  double t = 0.0;
  for (const MotionPhase& p : a.phases()) breaks[n++] = (t += p.duration);
  t = 0.0;
  for (const MotionPhase& p : b.phases()) breaks[n++] = (t += p.duration);
  std::sort(breaks.begin(), breaks.begin() + n);
  const auto jerk_at = [](const JointMotion& m, double time) {
    double start = 0.0;
    for (const MotionPhase& p : m.phases()) {
      if (time < start + p.duration) return p.jerk;
      start += p.duration;
    }
    return 0.0;
  };
  JointMotion out(a.start());
  double previous = 0.0;
  for (int k = 0; k < n; ++k) {
    const double length = breaks[k] - previous;
    if (length <= 1e-15 * std::max(1.0, breaks[k])) continue;
    const double mid = previous + length / 2.0;
    if (out.phases().size() == JointMotion::kMaxPhases) break;
    out.append(length, (1.0 - lambda) * jerk_at(a, mid) + lambda * jerk_at(b, mid));
    previous = breaks[k];
  }
  return out;
}

// Three ramps a0 -> p -> m -> af at +J, -J, +J taking exactly T (the no-limit family's structure, its middle ramp
// fixed by T): T gives p - m = D = (J T + a0 - af) / 2 and the final velocity p^2 - m^2 = K, so p + m = K / D; no
// free level is left. Where no limit binds it ends farthest along in that time: just above an optimum with a
// blocked interval every cruise member fell short of the goal and this one beyond it (e.g. 0.49190 s from
// (1.6798, -3.1422) to (1.7965, 3.0002) over 0.75714 under V 1.9404, A 4.2178, J 18.752: 4.8e-4 beyond).
std::optional<Candidate> three_ramps_of_duration(const Frame& f, double T) {
  const double D = (f.J * T + f.a0 - f.af) / 2.0;
  if (!(D > 0.0)) return std::nullopt;
  return three_ramps(f, D / f.J);
}

std::optional<JointMotion> family_of_duration(const JointMotion& braked, const MotionState& to,
                                              const MotionLimits& l, double T, const Levels& near) {
  if (!std::isfinite(l.jerk)) return std::nullopt;
  const Frame f = frame_of(braked.end(), to, l);
  MissBracket bracket;
  for (const Family family : {Family::four_ramps, Family::four_ramps_held, Family::trough_hold, Family::peak_hold,
                              Family::cruise_end_hold, Family::cruise_start_hold, Family::limit_then_trough_hold,
                              Family::peak_hold_then_limit}) {
    const bool at_limit = family == Family::four_ramps_held || family == Family::limit_then_trough_hold ||
                          family == Family::peak_hold_then_limit;
    if (at_limit && !std::isfinite(l.acceleration)) continue;
    for (const Frame& frame : {f, mirrored(f)}) {
      const Tolerance tol = tolerance_of(frame);
      const std::optional<Candidate> c = FixedDuration{frame, T, tol, family, near, bracket}.solve();
      if (!c) continue;
      Collector check;
      consider(*c, frame, tol, check);
      if (check.found) return realised(braked, check.best, check.best_dir, l);
    }
  }
  // A side still empty: the three ramps of that duration, in either frame.
  for (const Frame& frame : {f, mirrored(f)}) {
    if (bracket.short_of && bracket.beyond) continue;
    const std::optional<Candidate> c = three_ramps_of_duration(frame, T);
    if (!c) continue;
    const Tolerance tol = tolerance_of(frame);
    Collector check;
    const double miss = consider(*c, frame, tol, check);
    if (check.found) return realised(braked, check.best, check.best_dir, l);
    if (!std::isnan(miss)) FixedDuration{frame, T, tol, Family::four_ramps, near, bracket}.note(*c, miss);
  }
  if (!bracket.short_of || !bracket.beyond) return std::nullopt;
  const JointMotion below = realised(braked, *bracket.short_of, bracket.short_dir, l),
                    above = realised(braked, *bracket.beyond, bracket.beyond_dir, l);
  const double q_below = below.end().position, q_above = above.end().position;
  if (!(q_below < to.position && to.position < q_above)) return std::nullopt;
  return blend(below, above, (to.position - q_below) / (q_above - q_below));
}

// Where no cruise takes T: time optima to other end positions q' whose duration is exactly T, one below q1 and one
// above (T*(q') rises past T on each side), blended to end at q1.
std::optional<JointMotion> blend_of_duration(const MotionState& from, const MotionState& to, const MotionLimits& l,
                                             double T) {
  const auto fastest_to = [&](double q) {
    MotionState target = to;
    target.position = q;
    return time_optimal_motion(from, target, l);
  };
  std::array<std::optional<JointMotion>, 2> side;
  const double scale = std::max({std::abs(to.position - from.position), 1e-3,
                                 (std::isfinite(l.velocity) ? l.velocity : std::abs(to.velocity) + 1.0) * T});
  for (int k = 0; k < 2; ++k) {
    const double sign = k == 0 ? -1.0 : 1.0;
    double inner = to.position, outer = to.position + sign * scale;
    int doubling = 0;
    while (fastest_to(outer).duration() <= T && doubling++ < 60) outer = inner + 2.0 * (outer - inner);
    if (doubling > 60) return std::nullopt;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (inner + outer);
      if (mid == inner || mid == outer) break;
      (fastest_to(mid).duration() <= T ? inner : outer) = mid;
    }
    JointMotion candidate = fastest_to(inner);
    if (std::abs(candidate.duration() - T) > duration_tolerance(T)) return std::nullopt;  // a jump of T*(q')
    side[k] = candidate;
  }
  const double below = side[0]->end().position, above = side[1]->end().position;
  const double lambda = above > below ? (to.position - below) / (above - below) : 0.0;
  return blend(*side[0], *side[1], lambda);
}

// The motion ends at the goal, within the verification tolerances of the families.
bool reaches(const JointMotion& m, const MotionState& to, const MotionLimits& l) {
  const Frame f = frame_of(m.start(), to, l);
  const Tolerance tol = tolerance_of(f);
  const MotionState e = m.end();
  const auto travel = [&m] {
    double sum = 0.0;
    for (const MotionPhase& p : m.phases()) {
      sum += p.duration * std::max({std::abs(p.start.velocity), interior_peak_speed(p.start, p.duration, p.jerk),
                                    std::abs(advanced(p.start, p.duration, p.jerk).velocity)});
    }
    return sum;
  };
  // The phases are chained from the start position: its rounding (a few eps |q|) counts too, or a joint far from
  // zero moved by a tiny displacement is never verified. The travel can only loosen the tolerance from 1e-9 |h| up to
  // the problem's, so it is summed only where the error lies between the two (4 % of a synchronisation otherwise).
  const double rounding = 16.0 * std::numeric_limits<double>::epsilon() * std::abs(to.position);
  const double error = std::abs(e.position - to.position);
  const bool at_goal = error <= std::max(position_tolerance(f, tol, 0.0), rounding) ||
                       (error <= std::max(tol.position, rounding) &&
                        error <= std::max(position_tolerance(f, tol, travel()), rounding));
  return at_goal && std::abs(e.velocity - to.velocity) <= tol.velocity &&
         (!std::isfinite(l.jerk) || std::abs(e.acceleration - to.acceleration) <= tol.acceleration);
}

// The cruise family's motion of duration T after the brake (cruise_motion.h), not yet verified.
std::optional<JointMotion> cruise_after(const JointMotion& braked, const MotionState& to, const MotionLimits& l,
                                        double T) {
  const std::optional<CruiseMotion> c = cruise_of_duration(braked.end(), to, l, T - braked.duration(), -kInfinity);
  if (!c) return std::nullopt;
  return cruise_motion(braked, *c, l);
}

// Only a motion that verifiably takes T and ends at the goal is returned: `m` is emptied otherwise.
void keep_if_verified(std::optional<JointMotion>& m, const MotionState& to, const MotionLimits& l, double T) {
  if (m && (std::abs(m->duration() - T) > duration_tolerance(T) || !reaches(*m, to, l))) m.reset();
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

double duration_tolerance(double T) { return 1e-9 * std::max(1.0, T); }

bool BlockedIntervals::blocks(int k, double t) const {
  const double tol = duration_tolerance(t);
  return t > interval[k][0] + tol && t < interval[k][1] - tol;
}

bool BlockedIntervals::blocks(double t) const {
  for (int k = 0; k < count; ++k) {
    if (blocks(k, t)) return true;
  }
  return false;
}

double BlockedIntervals::next_feasible(double t) const {
  for (int k = 0; k < count; ++k) {
    if (blocks(k, t)) t = interval[k][1];
  }
  return t;
}

JointTiming plan_joint_motion(const MotionState& from, const MotionState& to, const MotionLimits& limits) {
  const Solved s = solve(from, to, limits);
  JointTiming timing{realised(s.braked, s.collector.best, s.collector.best_dir, limits), {}, {}, 0};
  // Distinct valid durations beyond the fastest, in pairs: each pair bounds a blocked interval. Distinct by 1e-9 of
  // max(1 s, the duration), and below 10 ms by 1e-7 of the duration: a joint cruising at V = 3.3 to a goal 5.2 mm
  // ahead takes 1.5689053 ms, its shallowest dip below V 2.9e-10 s longer, and its reversal 10.04 s, with no duration
  // between feasible; merged, the dip lost that blocked interval. (1e-9 of the duration throughout moved the bound
  // test's problem 10 to 0.98 % above its bound: the min-time search is chaotic at that level.)
  std::array<double, Collector::kMaxDurations> d = s.collector.durations;
  const int n = s.collector.duration_count;
  std::sort(d.begin(), d.begin() + n);
  int distinct = 0;
  for (int k = 0; k < n; ++k) {
    if (distinct == 0 || d[k] - d[distinct - 1] > std::min(1e-9 * std::max(1.0, d[k]), 1e-7 * d[k])) d[distinct++] = d[k];
  }
  const double brake = s.braked.duration();
  for (int k = 0; k < distinct; ++k) timing.solutions[timing.solution_count++] = brake + d[k];
  // The feasible durations are closed intervals whose ends are the valid solutions: [T*, inf) has one, [T*, b1] u
  // [b2, inf) three. An even count means the optimum is an isolated feasible duration, {T*} u [b, inf) (Berscheid &
  // Kroeger 2021 block two profiles so): v 1.774 -> 1.803 rad/s over 0.128 rad is one fastest change of 72 ms, and
  // a longer motion must dip below 1.774 rad/s to cover no more, which only 2.15 s allow.
  const int first = distinct % 2 == 0 ? 0 : 1;
  for (int k = first; k + 1 < distinct && timing.blocked.count < 2; k += 2) {
    timing.blocked.interval[timing.blocked.count++] = {brake + d[k], brake + d[k + 1]};
  }
  return timing;
}

JointMotion time_optimal_motion(const MotionState& from, const MotionState& to, const MotionLimits& limits) {
  const Solved s = solve(from, to, limits, true);
  return realised(s.braked, s.collector.best, s.collector.best_dir, limits);
}

std::optional<JointMotion> motion_of_duration(const MotionState& from, const MotionState& to,
                                              const MotionLimits& limits, double duration) {
  return motion_of_duration(from, to, limits, duration, plan_joint_motion(from, to, limits));
}

std::optional<JointMotion> motion_of_duration(const MotionState& from, const MotionState& to,
                                              const MotionLimits& limits, double duration, const JointTiming& timing) {
  const double T = duration, tol = duration_tolerance(T);
  if (T < timing.fastest.duration() - tol) return std::nullopt;
  if (T <= timing.fastest.duration() + tol) return timing.fastest;
  if (timing.blocked.blocks(T)) return std::nullopt;  // an interval's end is a solution: handled below
  for (int k = 1; k < timing.solution_count; ++k) {  // another family's solution takes exactly T
    if (std::abs(T - timing.solutions[k]) > tol) continue;
    const Solved s = solve(from, to, limits);
    for (int c = 0; c < s.collector.duration_count; ++c) {
      if (std::abs(s.braked.duration() + s.collector.durations[c] - T) > tol) continue;
      return realised(s.braked, s.collector.candidates[c], s.collector.dirs[c], limits);
    }
  }
  JointMotion braked(from);
  brake(braked, limits);
  std::optional<JointMotion> m = cruise_after(braked, to, limits, T);
  if (!m) m = family_of_duration(braked, to, limits, T - braked.duration(), levels_of(timing.fastest));
  if (!m) m = blend_of_duration(from, to, limits, T);
  keep_if_verified(m, to, limits, T);
  return m;
}

std::optional<JointMotion> cruise_motion_of_duration(const MotionState& from, const MotionState& to,
                                                     const MotionLimits& limits, double duration) {
  const JointMotion braked = checked_and_braked(from, to, limits);
  std::optional<JointMotion> m = cruise_after(braked, to, limits, duration);
  keep_if_verified(m, to, limits, duration);
  return m;
}

}  // namespace trajan
