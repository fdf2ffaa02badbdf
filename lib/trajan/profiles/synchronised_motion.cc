#include "trajan/profiles/synchronised_motion.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <limits>
#include <string>

#include "trajan/core/error.h"

namespace trajan {
namespace {

// Breaks of different joints closer than this fraction of the duration are one break: a few rounding errors of
// the sums of phase durations. A phase that short is dropped, so its jerk must not matter: at 1e-12 a last ramp of
// 3.9e-11 s under J = 849 (A = 0.026) went with a 219 s duration, and with it 3.3e-8 of the end acceleration.
constexpr double kBreakMergeTolerance = 16.0 * std::numeric_limits<double>::epsilon();

std::string joint_prefix(std::size_t i) { return "joint " + std::to_string(i + 1) + ": "; }

// The common factor k with x_i = k h_i for every joint, or NaN when there is none.
double common_ratio(const std::vector<double>& x, const std::vector<double>& h) {
  std::size_t ref = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (std::abs(h[i]) > std::abs(h[ref])) ref = i;
  }
  if (h[ref] == 0.0) return std::nan("");
  const double k = x[ref] / h[ref];
  for (std::size_t i = 0; i < h.size(); ++i) {
    if (std::abs(x[i] - k * h[i]) > 1e-12 * std::max(1.0, std::abs(x[i]))) return std::nan("");
  }
  return k;
}

// Phase synchronisation: one motion s(t) from 0 to 1 for all joints, q_i = q0_i + h_i s. Its limits are the
// tightest of V_i / |h_i|, A_i / |h_i|, J_i / |h_i| over the moving joints. std::nullopt where the boundary states
// do not lie along h or a joint would need braking.
std::optional<SynchronisedMotion> phase_synchronised(const std::vector<MotionState>& from,
                                                     const std::vector<MotionState>& to,
                                                     const std::vector<MotionLimits>& limits, double minimum) {
  const std::size_t n = from.size();
  std::vector<double> h(n), v0(n), a0(n), v1(n), a1(n);
  for (std::size_t i = 0; i < n; ++i) {
    h[i] = to[i].position - from[i].position;
    v0[i] = from[i].velocity, a0[i] = from[i].acceleration, v1[i] = to[i].velocity, a1[i] = to[i].acceleration;
  }
  const double kv0 = common_ratio(v0, h), ka0 = common_ratio(a0, h), kv1 = common_ratio(v1, h),
               ka1 = common_ratio(a1, h);
  if (std::isnan(kv0) || std::isnan(ka0) || std::isnan(kv1) || std::isnan(ka1)) return std::nullopt;
  MotionLimits path{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < n; ++i) {
    if (h[i] == 0.0) continue;
    const double scale = std::abs(h[i]);
    path.velocity = std::min(path.velocity, limits[i].velocity / scale);
    path.acceleration = std::min(path.acceleration, limits[i].acceleration / scale);
    path.jerk = std::min(path.jerk, limits[i].jerk / scale);
  }
  const MotionState start{0.0, kv0, ka0}, goal{1.0, kv1, ka1};
  const JointTiming timing = plan_joint_motion(start, goal, path);
  if (timing.fastest.brake_duration() > 0.0) return std::nullopt;
  double T = std::max(timing.fastest.duration(), minimum);
  T = timing.blocked.next_feasible(T);
  const std::optional<JointMotion> s = motion_of_duration(start, goal, path, T, timing);
  if (!s) return std::nullopt;
  SynchronisedMotion out;
  out.duration = s->duration();
  out.phase_synchronised = true;
  for (std::size_t i = 0; i < n; ++i) {
    JointMotion joint(from[i]);
    for (const MotionPhase& p : s->phases()) {
      joint.append_from(p.duration, h[i] * p.start.acceleration, h[i] * p.jerk);
    }
    out.joints.push_back(joint);
  }
  return out;
}

void check_arguments(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
                     const std::vector<MotionLimits>& limits, double minimum_duration) {
  const std::size_t n = from.size();
  if (to.size() != n || limits.size() != n || n == 0) {
    std::ostringstream m;
    m << "synchronised motion needs as many goals and limits as starts (at least one): got " << n << " starts, "
      << to.size() << " goals, " << limits.size() << " limits";
    throw InvalidInput(m.str());
  }
  if (!(minimum_duration >= 0.0) || !std::isfinite(minimum_duration)) {
    throw InvalidInput("minimum duration " + std::to_string(minimum_duration) + " must be finite and non-negative");
  }
}

// The call, the joint named in any refusal.
template <typename Call>
auto for_joint(std::size_t i, const Call& call) {
  try {
    return call();
  } catch (const InvalidInput& e) {
    throw InvalidInput(joint_prefix(i) + e.what());
  }
}

// A quick estimate of a joint's least duration, to plan the likely slowest joint first: the time-optimal trapezoid
// from (q0, v0) to (q1, v1) (accelerations jump, the boundary accelerations ignored; +A to the peak velocity u,
// u^2 = A h + (v0^2 + v1^2) / 2 in the direction of the first acceleration, a cruise where u would pass V, -A down)
// and one jerk ramp to A. On random 6-joint states (the benchmark's) it picks the slowest joint in 94 % of them.
double estimated_duration(const MotionState& from, const MotionState& to, const MotionLimits& l) {
  const double V = l.velocity, A = l.acceleration;
  double best = std::numeric_limits<double>::infinity();
  for (const double sign : {1.0, -1.0}) {
    const double h = sign * (to.position - from.position), v0 = sign * from.velocity, v1 = sign * to.velocity;
    const double u2 = A * h + (v0 * v0 + v1 * v1) / 2.0;
    if (!(u2 >= 0.0)) continue;
    const double u = std::min(std::sqrt(u2), V);
    const double cruise = u < V ? 0.0 : (h - (2.0 * u * u - v0 * v0 - v1 * v1) / (2.0 * A)) / V;
    if (u >= v0 && u >= v1 && cruise >= 0.0) best = std::min(best, (2.0 * u - v0 - v1) / A + cruise);
  }
  return std::isfinite(l.jerk) ? best + A / l.jerk : best;
}

// The joints' timings, each planned (plan_joint_motion) only when needed: a joint that has a cruise-family motion of
// the common duration (cruise_motion_of_duration) needs none, since the motion proves that duration feasible for
// it. Planned are the likely slowest joint, whose optimum starts the common duration, and the joints whose cruise
// search misses it: on the benchmark's random states one or two of six (a plan costs as much as a cruise search).
class LazyTimings {
 public:
  LazyTimings(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
              const std::vector<MotionLimits>& limits, std::vector<JointTiming> planned = {})
      : from_(from), to_(to), limits_(limits), planned_(std::move(planned)), slot_(from.size(), -1) {
    for (std::size_t i = 0; i < planned_.size(); ++i) slot_[i] = static_cast<int>(i);
    planned_.reserve(from.size());  // references into it stay valid
  }
  const JointTiming* find(std::size_t i) const { return slot_[i] < 0 ? nullptr : &planned_[slot_[i]]; }
  const JointTiming& plan(std::size_t i) {
    if (slot_[i] < 0) {
      planned_.push_back(for_joint(i, [&] { return plan_joint_motion(from_[i], to_[i], limits_[i]); }));
      slot_[i] = static_cast<int>(planned_.size()) - 1;
    }
    return planned_[slot_[i]];
  }
  void plan_all() {
    for (std::size_t i = 0; i < from_.size(); ++i) plan(i);
  }
  const std::vector<JointTiming>& planned() const { return planned_; }

 private:
  const std::vector<MotionState>& from_;
  const std::vector<MotionState>& to_;
  const std::vector<MotionLimits>& limits_;
  std::vector<JointTiming> planned_;
  std::vector<int> slot_;  // index into planned_, -1 where not planned
};

// Every joint's motion of duration T, into `joints` (cleared first): a planned joint's by motion_of_duration, any
// other's from the cruise family, or where that misses, after planning it. A joint planned here may be slower than T
// or blocked at it: T is then raised to the planned joints' least common duration and every joint starts over (at
// most once per joint). Returns the index of the first joint whose fixed-duration search finds no motion (planned),
// or the number of joints.
std::size_t motions_of_duration(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
                                const std::vector<MotionLimits>& limits, LazyTimings& timing, double& T,
                                std::vector<JointMotion>& joints) {
  for (;;) {
    joints.clear();
    joints.reserve(from.size());
    bool raised = false;
    for (std::size_t i = 0; i < from.size() && !raised; ++i) {
      std::optional<JointMotion> m;
      if (!timing.find(i)) {
        m = for_joint(i, [&] { return cruise_motion_of_duration(from[i], to[i], limits[i], T); });
        if (!m) {
          timing.plan(i);
          const double least = least_common_duration(timing.planned(), T);
          raised = least != T;
          T = least;
          if (raised) continue;
        }
      }
      if (!m) m = motion_of_duration(from[i], to[i], limits[i], T, *timing.find(i));
      if (!m) return i;
      joints.push_back(std::move(*m));
    }
    if (!raised) return from.size();
  }
}

}  // namespace

// Moving T to the end of one joint's blocked interval may land it in another joint's, so repeat until no joint
// moves it.
double least_common_duration(const std::vector<JointTiming>& timing, double minimum_duration) {
  double T = minimum_duration;
  for (const JointTiming& t : timing) T = std::max(T, t.fastest.duration());
  for (std::size_t pass = 0; pass <= 2 * timing.size() + 1; ++pass) {
    double next = T;
    for (const JointTiming& t : timing) next = t.blocked.next_feasible(next);
    if (next == T) break;
    T = next;
  }
  return T;
}

namespace {

SynchronisedMotion synchronise(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
                               const std::vector<MotionLimits>& limits, LazyTimings& timing,
                               const SynchronisationOptions& options) {
  const std::size_t n = from.size();
  if (options.mode == Synchronisation::phase) {
    timing.plan_all();  // every joint's states and limits checked, the joint named
    if (std::optional<SynchronisedMotion> s = phase_synchronised(from, to, limits, options.minimum_duration)) {
      return *s;
    }
  }
  std::size_t slowest = 0;
  double longest = -1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double estimate = estimated_duration(from[i], to[i], limits[i]);
    if (estimate > longest) slowest = i, longest = estimate;
  }
  timing.plan(slowest);
  double T = least_common_duration(timing.planned(), options.minimum_duration);
  // Where a joint's fixed-duration search finds no motion at T although T is not blocked (the searches miss motions
  // that hold the acceleration at a level below the limit: README "Known limits"), T moves on to the next duration
  // that joint is known to take (another family solution, or the end of a blocked interval), or, beyond them all,
  // grows in doubling steps, until every joint has a verified motion.
  SynchronisedMotion out;
  double step = 1e-9 * std::max(1.0, T);
  for (int attempt = 0; attempt < 64; ++attempt) {
    const std::size_t failed = motions_of_duration(from, to, limits, timing, T, out.joints);
    if (failed == n) {
      out.duration = T;
      return out;
    }
    out.smallest = false;
    const JointTiming& t = *timing.find(failed);
    double next = std::numeric_limits<double>::infinity();
    const double tol = duration_tolerance(T);
    for (int k = 0; k < t.solution_count; ++k) {
      if (t.solutions[k] > T + tol) next = std::min(next, t.solutions[k]);
    }
    for (int k = 0; k < t.blocked.count; ++k) {
      if (t.blocked.interval[k][1] > T + tol) next = std::min(next, t.blocked.interval[k][1]);
    }
    if (std::isfinite(next)) {
      // The first of 256 durations up to that known one at which the failing joint has a motion.
      constexpr int kSteps = 256;
      double found = next;
      for (int k = 1; k < kSteps; ++k) {
        const double candidate = T + (next - T) * k / kSteps;
        if (t.blocked.next_feasible(candidate) != candidate) continue;
        if (motion_of_duration(from[failed], to[failed], limits[failed], candidate, t)) {
          found = candidate;
          break;
        }
      }
      T = found;
    } else {
      T += step;
      step *= 2.0;
    }
    for (const JointTiming& other : timing.planned()) T = other.blocked.next_feasible(T);
  }
  std::ostringstream message;
  message << joint_prefix(out.joints.size()) << "no jerk-limited motion of a common duration was found up to " << T
          << " s";
  throw std::runtime_error(message.str());
}

}  // namespace

SynchronisedMotion synchronise_motions(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
                                       const std::vector<MotionLimits>& limits,
                                       const SynchronisationOptions& options) {
  check_arguments(from, to, limits, options.minimum_duration);
  LazyTimings timing(from, to, limits);
  return synchronise(from, to, limits, timing, options);
}

SynchronisedMotion synchronise_planned_motions(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
                                               const std::vector<MotionLimits>& limits, std::vector<JointTiming> timing,
                                               const SynchronisationOptions& options) {
  check_arguments(from, to, limits, options.minimum_duration);
  if (timing.size() != from.size()) {
    throw InvalidInput("synchronised motion needs a timing per joint: got " + std::to_string(timing.size()) +
                       " for " + std::to_string(from.size()) + " joints");
  }
  LazyTimings planned(from, to, limits, std::move(timing));
  return synchronise(from, to, limits, planned, options);
}

PiecewisePolynomial motion_polynomial(const JointMotion& motion) {
  SynchronisedMotion one;
  one.joints = {motion};
  one.duration = motion.duration();
  return motion_polynomial(one);
}

PiecewisePolynomial motion_polynomial(const SynchronisedMotion& motion) {
  const int n = static_cast<int>(motion.joints.size());
  if (n == 0) throw InvalidInput("a synchronised motion without joints has no trajectory");
  // The joints' durations agree with the common one within the fixed-duration search's tolerance (1e-9 T); the
  // polynomial lasts as long as the longest, so that no joint is cut short of its goal state.
  double T = motion.duration;
  for (const JointMotion& j : motion.joints) T = std::max(T, j.duration());
  if (!(T > 0.0)) throw InvalidInput("the motion takes no time (every joint starts at its goal, at rest)");
  // The union of the joints' breaks, each tagged with its joint; each joint's are sorted already, so they are
  // merged joint by joint (linear, where a sort of them all is not).
  struct JointBreak {
    double time;
    int joint;
  };
  std::size_t phases = 0;
  for (const JointMotion& j : motion.joints) phases += j.phases().size();
  std::vector<JointBreak> all, merged;
  all.reserve(phases);
  merged.reserve(phases);
  for (int i = 0; i < n; ++i) {
    const std::size_t sorted = all.size();
    double t = 0.0;
    for (const MotionPhase& p : motion.joints[i].phases()) all.push_back({t += p.duration, i});
    merged.resize(all.size());
    const auto middle = all.begin() + static_cast<std::ptrdiff_t>(sorted);
    std::merge(all.begin(), middle, middle, all.end(), merged.begin(),
               [](const JointBreak& a, const JointBreak& b) { return a.time < b.time; });
    all.swap(merged);
  }
  // The breaks kept (apart by more than the tolerance, inside (0, T)), and per kept break and joint how many of
  // the joint's phase ends fall on it: a joint's phase at a segment is then a running sum, without a search (whose
  // data-dependent branches cost more than the arithmetic). A phase end at or past T - tolerance is no break: the
  // joint's last phase runs to T.
  const double tolerance = kBreakMergeTolerance * std::max(1.0, T);
  std::vector<double> breaks{0.0};
  breaks.reserve(phases + 2);
  std::vector<unsigned char> phase_ends(static_cast<std::size_t>(n) * (phases + 1), 0);
  for (const JointBreak& b : all) {
    if (b.time >= T - tolerance) break;
    if (b.time > breaks.back() + tolerance) breaks.push_back(b.time);
    ++phase_ends[(breaks.size() - 1) * static_cast<std::size_t>(n) + static_cast<std::size_t>(b.joint)];
  }
  breaks.push_back(T);
  const std::size_t segments = breaks.size() - 1;
  std::vector<double> c(segments * n * 4);
  for (int i = 0; i < n; ++i) {
    const JointMotion& joint = motion.joints[i];
    const std::span<const MotionPhase> own = joint.phases();
    const int count = static_cast<int>(own.size());
    std::array<double, JointMotion::kMaxPhases + 1> phase_start{};
    for (int p = 0; p < count; ++p) phase_start[p + 1] = phase_start[p] + own[p].duration;
    int phase = 0;
    for (std::size_t k = 0; k < segments; ++k) {
      phase += phase_ends[k * static_cast<std::size_t>(n) + static_cast<std::size_t>(i)];
      double* out = &c[(k * n + i) * 4];
      if (count == 0) {
        out[0] = joint.start().position, out[1] = 0.0, out[2] = 0.0, out[3] = 0.0;
        continue;
      }
      // Past its own end (shorter than T by the fixed-duration search's tolerance) a joint holds its end
      // acceleration: zero jerk, so the acceleration stays continuous into whatever follows.
      const bool past_end = phase >= count;
      const MotionPhase& p = own[std::min(phase, count - 1)];
      const MotionState& s = past_end ? joint.end() : p.start;
      const double tau = breaks[k] - (past_end ? joint.duration() : phase_start[phase]);
      const double j = past_end ? 0.0 : p.jerk;
      out[0] = s.position + tau * (s.velocity + tau * (s.acceleration / 2.0 + tau * j / 6.0));
      out[1] = s.velocity + tau * (s.acceleration + tau * j / 2.0);
      out[2] = (s.acceleration + tau * j) / 2.0;
      out[3] = j / 6.0;
    }
  }
  return PiecewisePolynomial(std::move(breaks), n, 3, std::move(c));
}

}  // namespace trajan
