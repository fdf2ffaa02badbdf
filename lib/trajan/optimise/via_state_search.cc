#include "trajan/optimise/via_state_search.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "trajan/core/error.h"
#include "trajan/core/interruption.h"
#include "trajan/profiles/jerk_limited_motion.h"
#include "trajan/profiles/synchronised_motion.h"

namespace trajan::optimise {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kUnreachable = 1e30;  // F where a via state cannot be reached or left within the limits
// Budgets, measured on 25 random 2-6-joint problems with 1-5 via points: 400 evaluations per variable and 8
// restarts end 0.1-0.2 % lower than 100 and 3, in 3-8 times the time. 200 and 6 since the jerk-limited solver became
// twice as fast: with 100 and 3 a 2-joint, 2-via problem (the Ipopt / NLopt agreement test) ended 0.8 % above its
// grid bound once the cruise search found members it had missed; with 200 and 6 the 20 random problems of the bound
// test all end below their 100-step bounds. Not a cure: F has local minima within about 0.02 % of each other
// (problem 17 ends between 6.8126 and 6.8140 s as rounding or the budgets change, 1,000 and 20 giving 6.8140).
constexpr int kEvaluationsPerVariable = 200;
constexpr double kInitialStep = 0.1;   // of each variable's limit
constexpr double kTolerance = 1e-10;   // on each variable, relative to its limit
constexpr int kMaxRestarts = 6;
constexpr double kRestartGain = 1e-6;  // a restart that gains less (relative) ends the search from that start
// How close below a blocked interval's start a segment's duration ends on its edge (ends_at_blocked_edge): with 1e-6
// 104 of the 150 problems of the header's measurement were found, with 1e-4 108, and under a first form of the
// restart (its grid to 1e-6) 8 and 6 of them then stayed above their bounds.
constexpr double kBlockedEdge = 1e-4;

// A via state must be reachable and leavable within the limits (the solver would brake a start beyond them).
bool admissible(const Problem& p, const WaypointStates& s, int w, int i) {
  const double v = s.velocity(w, i), a = s.acceleration(w, i), V = p.limits.velocity[i];
  return std::abs(velocity_overshoot(v, a, p.limits.jerk[i])) <= V * (1.0 + 1e-12) && std::abs(v) <= V &&
         std::abs(a) <= p.limits.acceleration[i];
}

MotionState state(const Problem& p, const WaypointStates& s, int w, int i) {
  return {p.waypoints[static_cast<std::size_t>(w)].q[i], s.velocity(w, i), s.acceleration(w, i)};
}

double lower_bound(const Problem& p, int k) {
  const auto u = static_cast<std::size_t>(k);
  return u < p.optimise.min_segment_durations.size() ? p.optimise.min_segment_durations[u] : 0.0;
}

// f(), or `none` where the candidate's states cannot be reached or left within the limits (InvalidInput) or where
// the solvers fail on them: the jerk-limited solver's "no profile found" (the search drives via states onto the
// edges of what a profile family reaches, where its quartics are least well conditioned: one such root, 1e-8 of the
// quartic's scale, was lost until the closed form's count was checked), or synchronisation finding no common
// duration. The search only moves on: every result is verified.
template <typename F, typename T>
T or_unreachable(F f, T none) {
  try {
    return f();
  } catch (const std::runtime_error&) {
    return none;
  } catch (const std::logic_error&) {
    return none;
  }
}

// The segment's least common duration from its joints' timings, as time synchronisation realises it
// (profiles/synchronised_motion.h) and the trajectory takes: at least every joint's optimum, past every joint's
// blocked durations and any duration a joint's fixed-duration search misses (up to 256 more solves).
double segment_least_duration(const Problem& p, const WaypointStates& s, int k, const std::vector<JointTiming>& timing) {
  std::vector<MotionState> from, to;
  std::vector<MotionLimits> limits;
  for (int i = 0; i < p.num_joints(); ++i) {
    from.push_back(state(p, s, k, i));
    to.push_back(state(p, s, k + 1, i));
    limits.push_back(joint_motion_limits(p, i));
  }
  return or_unreachable(
      [&] {
        return synchronise_planned_motions(from, to, limits, timing, {.minimum_duration = lower_bound(p, k)}).duration;
      },
      kInfinity);
}

// One joint's timing over one segment (plan_joint_motion), or none where a state cannot be reached or left within
// the limits.
std::optional<JointTiming> joint_timing(const Problem& p, const WaypointStates& s, int k, int i) {
  if (!admissible(p, s, k, i)) return std::nullopt;
  return or_unreachable(
      [&] {
        return std::optional<JointTiming>(
            plan_joint_motion(state(p, s, k, i), state(p, s, k + 1, i), joint_motion_limits(p, i)));
      },
      std::optional<JointTiming>());
}

// F over the free via variables. Two economies, measured on the benchmark's 6-joint problems (F evaluations are
// the search's whole cost): a joint's timing is recomputed only when its own states at either end of a segment
// changed (a step of the simplex moves a few variables), and the fixed-duration motions that make a segment's
// duration exact are built only where the total would beat the best so far. A duration a fixed-duration search
// misses counts as unreachable: synchronising past it (segment_least_duration), the search had found such points
// and spent 90 % of its time there (6 ms per evaluation on one problem). Every other
// value is the timings' least common duration, a lower bound that can only steer the simplex: NLopt keeps the
// lowest value it was given, and every value below the best was made exact first.
class Objective {
 public:
  Objective(const Problem& p, const WaypointStates& start) : p_(p), states_(start) {
    const int n = p.num_joints(), segments = static_cast<int>(p.waypoints.size()) - 1;
    for (int w = 1; w < segments; ++w) {
      const Waypoint& via = p.waypoints[static_cast<std::size_t>(w)];
      for (int i = 0; i < n; ++i) {
        if (!via.qd) free_.push_back({w, i, 0, p.limits.velocity[i]});
        if (!via.qdd) free_.push_back({w, i, 1, p.limits.acceleration[i]});
      }
    }
    for (const Variable& v : free_) point_.push_back(value(v) = std::clamp(value(v), -v.limit, v.limit));
    const auto K = static_cast<std::size_t>(segments);
    timing_.assign(K, std::vector<JointTiming>(static_cast<std::size_t>(n)));
    reachable_.assign(K, std::vector<bool>(static_cast<std::size_t>(n), false));
    stale_.assign(K, std::vector<bool>(static_cast<std::size_t>(n), true));
    segment_stale_.assign(K, true);
    durations_.assign(K, kInfinity);
    exact_.assign(K, false);
  }

  // From now on a duration a fixed-duration search misses counts as synchronisation realises it, not as
  // unreachable (segment_least_duration); every segment is evaluated afresh.
  void search_past_misses() {
    past_misses_ = true;
    for (auto& joints : stale_) joints.assign(joints.size(), true);
    segment_stale_.assign(segment_stale_.size(), true);
    best_ = kInfinity;
  }

  int size() const { return static_cast<int>(free_.size()); }
  const std::vector<double>& point() const { return point_; }
  std::vector<double> limits() const {
    std::vector<double> l;
    for (const Variable& v : free_) l.push_back(v.limit);
    return l;
  }

  double operator()(const double* y) {
    ++evaluations_;
    for (std::size_t j = 0; j < point_.size(); ++j) {
      if (point_[j] == y[j]) continue;
      value(free_[j]) = point_[j] = y[j];
      const auto w = static_cast<std::size_t>(free_[j].waypoint), i = static_cast<std::size_t>(free_[j].joint);
      stale_[w - 1][i] = stale_[w][i] = true;
      segment_stale_[w - 1] = segment_stale_[w] = true;
    }
    double f = 0.0;
    for (std::size_t k = 0; k < durations_.size(); ++k) f += timed_duration(k);
    // A tie is no gain, and is not offered as one: a step that moves only joints which are not the slowest leaves
    // the timed total at the best, and as an equal value the simplex could end on it unverified, where a
    // fixed-duration motion can miss (a random 2-joint, 3-via problem ended every search on such a point,
    // unreachable). Verifying ties instead costs twice the time on the 20 random problems of the bound test.
    if (f == best_) return std::nextafter(f, kInfinity);
    if (f < best_) {
      f = 0.0;
      for (std::size_t k = 0; k < durations_.size(); ++k) f += exact_duration(k);
      best_ = std::min(best_, f);
    }
    return std::isfinite(f) ? f : kUnreachable;
  }

  // The states at the last point, their durations exact.
  WaypointStates states() {
    WaypointStates s = states_;
    s.durations.resize(durations_.size());
    for (std::size_t k = 0; k < durations_.size(); ++k) s.durations[k] = exact_duration(k);
    return s;
  }
  int evaluations() const { return evaluations_; }

 private:
  struct Variable {
    int waypoint, joint, which;  // which: 0 velocity, 1 acceleration
    double limit;
  };
  // The entry of `states` (mutable or not) that variable v is.
  template <typename States>
  static auto& entry(States& states, const Variable& v) {
    return v.which == 0 ? states.velocity(v.waypoint, v.joint) : states.acceleration(v.waypoint, v.joint);
  }
  double& value(const Variable& v) { return entry(states_, v); }
  double value(const Variable& v) const { return entry(states_, v); }

  // Segment k's least common duration from its joints' timings, the stale ones replanned.
  double timed_duration(std::size_t k) {
    if (!segment_stale_[k]) return durations_[k];
    segment_stale_[k] = false;
    for (std::size_t i = 0; i < timing_[k].size(); ++i) {
      if (!stale_[k][i]) continue;
      std::optional<JointTiming> t = joint_timing(p_, states_, static_cast<int>(k), static_cast<int>(i));
      reachable_[k][i] = t.has_value();
      if (t) timing_[k][i] = std::move(*t);
      stale_[k][i] = false;
    }
    exact_[k] = false;
    bool all = true;
    for (const bool r : reachable_[k]) all = all && r;
    return durations_[k] = all ? least_common_duration(timing_[k], lower_bound(p_, static_cast<int>(k))) : kInfinity;
  }

  // The same made exact: every joint's motion of that duration, or where a joint's fixed-duration search misses
  // it, unreachable (or, past misses, what synchronisation realises).
  double exact_duration(std::size_t k) {
    const double T = timed_duration(k);
    if (exact_[k] || !std::isfinite(T)) return T;
    exact_[k] = true;
    const int segment = static_cast<int>(k);
    for (std::size_t i = 0; i < timing_[k].size(); ++i) {
      const int joint = static_cast<int>(i);
      if (!motion_of_duration(state(p_, states_, segment, joint), state(p_, states_, segment + 1, joint),
                              joint_motion_limits(p_, joint), T, timing_[k][i])) {
        return durations_[k] = past_misses_ ? segment_least_duration(p_, states_, segment, timing_[k]) : kInfinity;
      }
    }
    return T;
  }

  const Problem& p_;
  WaypointStates states_;
  bool past_misses_ = false;
  std::vector<Variable> free_;
  // The free variables' values in states_, in the order of free_ (what NLopt's point is compared with: a contiguous
  // copy, since a step changes a few of them and at 50 via points the comparison through states_ cost a tenth of the
  // search).
  std::vector<double> point_;
  std::vector<std::vector<JointTiming>> timing_;  // [segment][joint]
  std::vector<std::vector<bool>> reachable_, stale_;
  std::vector<bool> segment_stale_;  // some joint of the segment is stale
  std::vector<double> durations_;  // the timings' least common duration, exact where exact_
  std::vector<bool> exact_;
  double best_ = kInfinity;  // the lowest exact total so far
  int evaluations_ = 0;
};

double total(const WaypointStates& s) {
  double sum = 0.0;
  for (const double T : s.durations) sum += T;
  return sum;
}

double call_objective(unsigned, const double* y, double*, void* data) {
  if (stop_requested()) nlopt_force_stop(static_cast<std::pair<Objective*, nlopt_opt>*>(data)->second);
  return (*static_cast<std::pair<Objective*, nlopt_opt>*>(data)->first)(y);
}

// One local search; returns the best states it reached (a failed run keeps the start).
WaypointStates local_search(const Problem& p, const WaypointStates& start, double seconds, int& evaluations) {
  Objective f(p, start);
  const auto m = static_cast<unsigned>(f.size());
  const std::vector<double> start_point = f.point();
  std::vector<double> y = start_point;
  double start_value = f(y.data());
  // A start on a fixed-duration miss (a grid optimum can lie on one) would leave every neighbour unreachable too.
  if (!(start_value < kUnreachable)) {
    f.search_past_misses();
    start_value = f(y.data());
  }
  if (m > 0 && seconds > 0.0) {
    const std::vector<double> limits = f.limits();
    std::vector<double> lo(m), hi(m), step(m), tolerance(m);
    for (unsigned j = 0; j < m; ++j) {
      lo[j] = -limits[j], hi[j] = limits[j];
      step[j] = kInitialStep * limits[j];
      tolerance[j] = kTolerance * limits[j];
    }
    nlopt_opt opt = nlopt_create(NLOPT_LN_SBPLX, m);
    std::pair<Objective*, nlopt_opt> context{&f, opt};
    nlopt_set_lower_bounds(opt, lo.data());
    nlopt_set_upper_bounds(opt, hi.data());
    nlopt_set_initial_step(opt, step.data());
    nlopt_set_xtol_abs(opt, tolerance.data());
    nlopt_set_maxeval(opt, kEvaluationsPerVariable * static_cast<int>(m));
    nlopt_set_maxtime(opt, seconds);
    nlopt_set_min_objective(opt, call_objective, &context);
    double best = start_value;
    const nlopt_result status = nlopt_optimize(opt, y.data(), &best);
    nlopt_destroy(opt);
    // NLopt returns its best point; a failure (negative status) may leave y anywhere, so the start is kept then.
    if (status < 0 || !(best <= start_value)) y = start_point;
    f(y.data());
  }
  evaluations += f.evaluations();
  return f.states();
}

}  // namespace

double joint_least_duration(const Problem& p, const WaypointStates& s, int k, int i) {
  if (!admissible(p, s, k, i)) return kInfinity;
  return or_unreachable(
      [&] {
        return time_optimal_motion(state(p, s, k, i), state(p, s, k + 1, i), joint_motion_limits(p, i)).duration();
      },
      kInfinity);
}

Eigen::MatrixXd joint_least_durations(const Problem& problem, const WaypointStates& states) {
  Eigen::MatrixXd T(static_cast<Eigen::Index>(problem.waypoints.size()) - 1, problem.num_joints());
  for (int k = 0; k < T.rows(); ++k) {
    for (int i = 0; i < T.cols(); ++i) T(k, i) = joint_least_duration(problem, states, k, i);
  }
  return T;
}

std::vector<double> least_durations(const Problem& problem, const WaypointStates& states) {
  std::vector<double> T(problem.waypoints.size() - 1);
  for (std::size_t k = 0; k < T.size(); ++k) {
    const int segment = static_cast<int>(k);
    std::vector<JointTiming> timing;
    for (int i = 0; i < problem.num_joints(); ++i) {
      std::optional<JointTiming> t = joint_timing(problem, states, segment, i);
      if (!t) break;
      timing.push_back(std::move(*t));
    }
    T[k] = static_cast<int>(timing.size()) == problem.num_joints()
               ? segment_least_duration(problem, states, segment, timing)
               : kInfinity;
  }
  return T;
}

bool ends_at_blocked_edge(const Problem& problem, const WaypointStates& states) {
  for (int k = 0; k + 1 < static_cast<int>(problem.waypoints.size()); ++k) {
    const double T = states.durations[static_cast<std::size_t>(k)];
    for (int i = 0; i < problem.num_joints(); ++i) {
      const std::optional<JointTiming> timing = joint_timing(problem, states, k, i);
      if (!timing) continue;
      for (int b = 0; b < timing->blocked.count; ++b) {
        const double start = timing->blocked.interval[static_cast<std::size_t>(b)][0];
        if (start >= T - duration_tolerance(T) && start <= T * (1.0 + kBlockedEdge)) return true;
      }
    }
  }
  return false;
}

ViaStateSearch search_via_states(const Problem& problem, const std::vector<WaypointStates>& starts,
                                 const NlpOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  ViaStateSearch best{starts.front(), kInfinity, 0, 0};
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    // Every start gets an equal share of what is left of the time bound.
    const double share = (options.max_seconds - elapsed) / static_cast<double>(starts.size() - s);
    // Restarted from its own result with a fresh simplex until a restart gains nothing: the simplex collapses onto
    // kinks, and a new one often finds a way on.
    WaypointStates reached = starts[s];
    const auto start_began = std::chrono::steady_clock::now();
    const auto used = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_began).count();
    };
    double previous = kInfinity;
    for (int restart = 0; restart < kMaxRestarts; ++restart) {
      reached = local_search(problem, reached, share - used(), best.evaluations);
      const double now = total(reached);
      if (!(now < previous * (1.0 - kRestartGain))) break;
      previous = now;
    }
    const double duration = total(reached);
    if (duration < best.duration) {
      best.states = reached;
      best.duration = duration;
      best.best_start = static_cast<int>(s);
    }
  }
  return best;
}

}  // namespace trajan::optimise
