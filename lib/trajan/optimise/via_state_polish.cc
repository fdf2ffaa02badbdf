#include "trajan/optimise/via_state_polish.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trajan/optimise/via_state_search.h"

namespace trajan::optimise {
namespace {

constexpr double kNearlySlowest = 0.05;   // joints within this fraction of a segment's slowest are constrained
// The via variables' ranges, in whose units the trust region and difference steps are set: V, and for accelerations
// the holdable one (waypoint_states.h), below A where the jerk limit is far below it. In units of A (3.6 where the
// holdable is 0.14 on a random 2-joint problem) the trust region spanned every holdable acceleration, and the polish
// made no step where the exact total fell along a line to the 100-step bound's via states (0.0047 % below); on the
// 150 random problems of that class ended above their bound 3 -> 1, the realistic ones unchanged (there A is holdable).
constexpr double kTrustRegion = 0.05;     // each via variable moves at most this fraction of its range
constexpr double kDifferenceStep = 1e-7;  // of each variable's range, for the central differences of T*
constexpr int kMaxRounds = 10;
// SLSQP is dense (a least-squares QP of all variables per iteration): above this many via variables (16 via points
// of 6 joints) one round took seconds, so no NLP has more.
constexpr int kMaxVariables = 200;
constexpr double kConstraintTolerance = 1e-6;  // [s]
constexpr int kMaxIterations = 500;       // SLSQP evaluations per round
constexpr double kRoundGain = 1e-9;       // a round that gains less (relative) ends the polish
// Problems of more via points are polished window by window: this many via points at a time, the states at its ends
// held, the window moved on by one via point, in sweeps along the problem until one gains less than kRoundGain or
// after kMaxSweeps (fewer via points where the joints are so many that a window would exceed kMaxVariables).
// Measured on the benchmark's 50-via problem after its search, two sweeps: windows of 3 via points moved by one
// lowered it by 2.9e-5 relative in 0.6 s, as much as windows of 4 in 1.0 s; of 2, 2.0e-5 in 0.2 s; moved on by two
// or more, 0.6e-5..2.2e-5.
constexpr int kWindowViaPoints = 3;
constexpr int kMaxSweeps = 3;

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s;
}

// x = pack_states: T_0 .. T_{K-1}, then (v, a) of every via point and joint. Constraint rows: one T*_ik - T_k <= 0
// per constrained pair, then one v + a |a| / (2 J) in [-V, V] per via point and joint (the velocity once the
// acceleration has ramped to zero after it; the one it was reached from is hold_via_states').
class EpigraphNlp final : public Nlp {
 public:
  EpigraphNlp(const Problem& p, const WaypointStates& start) : p_(p), x0_(pack_states(p, start)) {
    segments_ = static_cast<int>(p.waypoints.size()) - 1;
    n_ = p.num_joints();
    const Eigen::MatrixXd own = joint_least_durations(p, start);
    for (int k = 0; k < segments_; ++k) {
      const double slowest = own.row(k).maxCoeff();
      for (int i = 0; i < n_; ++i) {
        if (own(k, i) >= (1.0 - kNearlySlowest) * slowest) pairs_.push_back({k, i});
      }
    }
  }

  int num_variables() const override { return static_cast<int>(x0_.size()); }
  int num_constraints() const override { return static_cast<int>(pairs_.size()) + (segments_ - 1) * n_; }

  void variable_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo.setConstant(num_variables(), 0.0);
    hi.setConstant(num_variables(), std::numeric_limits<double>::infinity());
    for (int w = 1; w < segments_; ++w) {
      const Waypoint& via = p_.waypoints[static_cast<std::size_t>(w)];
      for (int i = 0; i < n_; ++i) {
        const int v = via_state_index(segments_, n_, w, i);
        bound(lo, hi, v, via.qd.has_value());
        bound(lo, hi, v + 1, via.qdd.has_value());
      }
    }
  }

  void constraint_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo.setConstant(num_constraints(), -std::numeric_limits<double>::infinity());
    hi.setZero(num_constraints());
    int r = static_cast<int>(pairs_.size());
    for (int w = 1; w < segments_; ++w) {
      for (int i = 0; i < n_; ++i, ++r) lo[r] = -p_.limits.velocity[i], hi[r] = p_.limits.velocity[i];
    }
  }

  Eigen::VectorXd initial_point() const override { return x0_; }
  double objective(const Eigen::VectorXd& x) const override { return x.head(segments_).sum(); }
  Eigen::VectorXd objective_gradient(const Eigen::VectorXd&) const override {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(num_variables());
    g.head(segments_).setOnes();
    return g;
  }

  Eigen::VectorXd constraints(const Eigen::VectorXd& x) const override {
    const WaypointStates s = unpack_states(p_, x);
    Eigen::VectorXd g(num_constraints());
    int r = 0;
    for (const Pair& pr : pairs_) g[r++] = joint_least_duration(p_, s, pr.segment, pr.joint) - x[pr.segment];
    for (int w = 1; w < segments_; ++w) {
      for (int i = 0; i < n_; ++i) {
        const double a = s.acceleration(w, i);
        g[r++] = s.velocity(w, i) + a * std::abs(a) / (2.0 * p_.limits.jerk[i]);
      }
    }
    return g;
  }

  std::vector<std::pair<int, int>> jacobian_structure() const override {
    std::vector<std::pair<int, int>> nz;
    int r = 0;
    for (const Pair& pr : pairs_) {
      nz.push_back({r, pr.segment});
      for (const int c : state_columns(pr)) nz.push_back({r, c});
      ++r;
    }
    for (int w = 1; w < segments_; ++w) {
      for (int i = 0; i < n_; ++i, ++r) {
        const int v = via_state_index(segments_, n_, w, i);
        nz.push_back({r, v});
        nz.push_back({r, v + 1});
      }
    }
    return nz;
  }

  Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const override {
    std::vector<double> values;
    for (const Pair& pr : pairs_) {
      values.push_back(-1.0);
      for (const int c : state_columns(pr)) values.push_back(slope(x, pr, c));
    }
    const WaypointStates s = unpack_states(p_, x);
    for (int w = 1; w < segments_; ++w) {
      for (int i = 0; i < n_; ++i) {
        values.push_back(1.0);
        values.push_back(std::abs(s.acceleration(w, i)) / p_.limits.jerk[i]);
      }
    }
    return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  }

 private:
  struct Pair {
    int segment, joint;
  };

  // A via variable's bounds: its range, within the trust region around the start; fixed where the problem gives it.
  void bound(Eigen::VectorXd& lo, Eigen::VectorXd& hi, int c, bool given) const {
    const double range = range_of(c), radius = given ? 0.0 : kTrustRegion * range;
    lo[c] = std::max(-range, x0_[c] - radius);
    hi[c] = std::min(range, x0_[c] + radius);
  }

  // The via variables T*_ik depends on: the (v, a) at either end of segment k that is a via point.
  std::vector<int> state_columns(const Pair& pr) const {
    std::vector<int> c;
    for (const int w : {pr.segment, pr.segment + 1}) {
      if (w == 0 || w == segments_) continue;
      const int v = via_state_index(segments_, n_, w, pr.joint);
      c.push_back(v);
      c.push_back(v + 1);
    }
    return c;
  }

  double range_of(int c) const {
    const int joint = ((c - segments_) / 2) % n_;
    return (c - segments_) % 2 == 0 ? p_.limits.velocity[joint] : holdable_acceleration(p_, joint);
  }

  // dT*_ik / dx_c by central differences; one-sided where one side leaves the states that can be held.
  double slope(const Eigen::VectorXd& x, const Pair& pr, int c) const {
    const double h = kDifferenceStep * range_of(c);
    Eigen::VectorXd y = x;
    y[c] = x[c] + h;
    const double up = joint_least_duration(p_, unpack_states(p_, y), pr.segment, pr.joint);
    y[c] = x[c] - h;
    const double down = joint_least_duration(p_, unpack_states(p_, y), pr.segment, pr.joint);
    if (std::isfinite(up) && std::isfinite(down)) return (up - down) / (2.0 * h);
    const double here = joint_least_duration(p_, unpack_states(p_, x), pr.segment, pr.joint);
    if (std::isfinite(up)) return (up - here) / h;
    if (std::isfinite(down)) return (here - down) / h;
    return 0.0;
  }

  const Problem& p_;
  Eigen::VectorXd x0_;
  int segments_ = 0, n_ = 0;
  std::vector<Pair> pairs_;
};

// The NLP's rows hold the velocity after each via point, v + a|a| / (2J), within the limit; the state must also be
// reachable, the velocity it came from, v - a|a| / (2J), within it: |v| + a^2 / (2J) <= V. Where the NLP's point
// leaves that, its |a| is lowered onto it. Without this the polish of a random 6-joint, 3-via problem, 0.019 % lower,
// was discarded (the segment before could not reach a via state); as two rows in the NLP, both active with one
// gradient wherever a joint passes a via point at its velocity limit, SLSQP crept (the benchmark's 10-via problem:
// windows of ten rounds at 500 evaluations each, 2.4 times the time), and so it did with the one smooth row
// v^2 - (V - a^2 / (2J))^2 <= 0.
void hold_via_states(const Problem& p, WaypointStates& s) {
  for (int w = 1; w + 1 < static_cast<int>(p.waypoints.size()); ++w) {
    for (int i = 0; i < p.num_joints(); ++i) {
      double& a = s.acceleration(w, i);
      const double room = std::max(0.0, p.limits.velocity[i] - std::abs(s.velocity(w, i)));
      if (a * a / (2.0 * p.limits.jerk[i]) > room) a = std::copysign(std::sqrt(2.0 * p.limits.jerk[i] * room), a);
    }
  }
}

// Rounds of the epigraph NLP from `best` (durations and total exact), re-centred at each, while they gain.
void polish_rounds(const Problem& problem, const NlpOptions& options, ViaStatePolish& best) {
  NlpOptions quiet = options;
  quiet.on_iteration = nullptr;
  quiet.max_iterations = kMaxIterations;
  quiet.nlopt_algorithm = "slsqp";
  // Only the via states are kept (the durations are recomputed exactly), so an iterate a little outside the
  // linearised constraints is as good as any: NLopt returns the best point within this tolerance, and at 1e-9 that
  // was often the start (SLSQP's iterates approach the nonlinear constraints only linearly).
  quiet.constraint_tolerance = kConstraintTolerance;
  // Each round re-centres the trust region and re-chooses the constrained joints at the last result.
  for (int round = 0; round < kMaxRounds; ++round) {
    const EpigraphNlp nlp(problem, best.states);
    const NlpResult solved = solve_with_nlopt(nlp, quiet);
    best.iterations += solved.iterations;
    ++best.rounds;
    WaypointStates polished = unpack_states(problem, solved.x);
    hold_via_states(problem, polished);
    polished.durations = least_durations(problem, polished);
    const double after = sum(polished.durations);
    if (!(after < best.duration)) break;
    const bool small_gain = after > best.duration * (1.0 - kRoundGain);
    best.states = std::move(polished);
    best.duration = after;
    best.improved = true;
    if (small_gain) break;
  }
}

// Waypoints `first` .. `last` of the problem as a problem of their own, its ends held at the states of `states`.
Problem window_problem(const Problem& problem, const WaypointStates& states, int first, int last) {
  Problem window = problem;
  window.waypoints.assign(problem.waypoints.begin() + first, problem.waypoints.begin() + last + 1);
  window.waypoints.front().qd = states.velocity.row(first).transpose();
  window.waypoints.front().qdd = states.acceleration.row(first).transpose();
  window.waypoints.back().qd = states.velocity.row(last).transpose();
  window.waypoints.back().qdd = states.acceleration.row(last).transpose();
  std::vector<double>& least = window.optimise.min_segment_durations;
  const auto begin = static_cast<std::size_t>(first), end = static_cast<std::size_t>(last);
  least.assign(least.begin() + static_cast<std::ptrdiff_t>(std::min(begin, least.size())),
               least.begin() + static_cast<std::ptrdiff_t>(std::min(end, least.size())));
  return window;
}

// Sweeps of windows of `via_points` via points along the problem; a window's polish changes only its own
// segments, so the whole total falls by what the window's does.
void polish_windows(const Problem& problem, const NlpOptions& options, int via_points, ViaStatePolish& best) {
  const int segments = static_cast<int>(problem.waypoints.size()) - 1;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    const double before = best.duration;
    for (int first = 0; first + via_points < segments; ++first) {
      const int last = first + via_points + 1, rows = last - first + 1;
      const Problem window = window_problem(problem, best.states, first, last);
      ViaStatePolish part{{}, 0.0, false, 0, 0};
      part.states = {{best.states.durations.begin() + first, best.states.durations.begin() + last},
                     best.states.velocity.middleRows(first, rows), best.states.acceleration.middleRows(first, rows)};
      part.duration = sum(part.states.durations);
      polish_rounds(window, options, part);
      best.rounds += part.rounds;
      best.iterations += part.iterations;
      if (!part.improved) continue;
      std::copy(part.states.durations.begin(), part.states.durations.end(), best.states.durations.begin() + first);
      best.states.velocity.middleRows(first, rows) = part.states.velocity;
      best.states.acceleration.middleRows(first, rows) = part.states.acceleration;
      best.duration = sum(best.states.durations);
      best.improved = true;
    }
    if (!(best.duration < before * (1.0 - kRoundGain))) break;
  }
}

}  // namespace

ViaStatePolish polish_via_states(const Problem& problem, const WaypointStates& start, const NlpOptions& options) {
  ViaStatePolish best{start, 0.0, false, 0, 0};
  best.states.durations = least_durations(problem, start);
  best.duration = sum(best.states.durations);
  if (!std::isfinite(best.duration)) return best;
  const int via_points = static_cast<int>(problem.waypoints.size()) - 2;
  const int per_window = std::min(kWindowViaPoints, kMaxVariables / (2 * problem.num_joints()));
  if (via_points <= per_window) {
    polish_rounds(problem, options, best);
  } else if (per_window >= 1) {
    polish_windows(problem, options, per_window, best);
  }
  return best;
}

}  // namespace trajan::optimise
