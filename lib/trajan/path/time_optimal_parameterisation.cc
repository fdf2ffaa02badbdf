#include "trajan/path/time_optimal_parameterisation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "trajan/core/error.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/path/path_grid.h"
#include "trajan/path/timed_path.h"

namespace trajan {
namespace {

// alpha x + beta u <= gamma, in x = sdot^2 and u = sddot.
struct Row {
  double alpha, beta, gamma;
};

struct Interval {
  double lo, hi;
  bool empty() const { return !(lo <= hi); }
};

// The x for which some u satisfies every row, within `x`: the projection of the polygon in (x, u) onto x, exactly
// (Fourier-Motzkin: every pair of a lower and an upper bound on u gives one bound on x).
Interval project(const std::vector<Row>& rows, Interval x) {
  struct Bound {
    double p, q;  // u <= p + q x (upper) or u >= p + q x (lower)
  };
  std::vector<Bound> upper, lower;
  for (const Row& r : rows) {
    if (r.beta == 0.0) {
      if (r.alpha > 0.0) x.hi = std::min(x.hi, r.gamma / r.alpha);
      else if (r.alpha < 0.0) x.lo = std::max(x.lo, r.gamma / r.alpha);
      else if (r.gamma < 0.0) return {1.0, 0.0};
      continue;
    }
    (r.beta > 0.0 ? upper : lower).push_back({r.gamma / r.beta, -r.alpha / r.beta});
  }
  for (const Bound& l : lower) {
    for (const Bound& m : upper) {
      // l.p + l.q x <= m.p + m.q x
      const double slope = l.q - m.q, room = m.p - l.p;
      if (slope > 0.0) x.hi = std::min(x.hi, room / slope);
      else if (slope < 0.0) x.lo = std::max(x.lo, room / slope);
      else if (room < 0.0) return {1.0, 0.0};
    }
  }
  return x;
}

// The largest u that satisfies every row at this x (the rows are feasible there).
double largest_acceleration(const std::vector<Row>& rows, double x) {
  double u = INFINITY;
  for (const Row& r : rows) {
    if (r.beta > 0.0) u = std::min(u, (r.gamma - r.alpha * x) / r.beta);
  }
  return u;
}

class Parameterisation {
 public:
  Parameterisation(const PiecewisePolynomial& path, const JointLimits& limits, const ParameterisationOptions& o)
      : path_(path), limits_(limits), options_(o), n_(path.num_joints()) {
    check();
    grid_ = path_grid(path_, limits_, options_);
  }

  TimeOptimalPath solve() {
    std::vector<double> speeds(grid_.size(), 0.0);  // sdot where friction is evaluated
    std::vector<double> x, x_max;
    int passes = 1;
    for (;; ++passes) {
      const std::vector<Interval> controllable = backward(speeds);
      x = forward(controllable, speeds);
      x_max.clear();
      for (const Interval& k : controllable) x_max.push_back(k.hi);
      if (!has_friction() || passes >= options_.max_friction_passes) break;
      double change = 0.0, scale = 0.0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        change = std::max(change, std::abs(x[i] - speeds[i] * speeds[i]));
        scale = std::max(scale, x[i]);
      }
      for (std::size_t i = 0; i < x.size(); ++i) speeds[i] = std::sqrt(std::max(x[i], 0.0));
      if (passes > 1 && change <= options_.friction_tolerance * std::max(scale, 1e-300)) break;
    }
    std::vector<double> s, u;
    for (const GridPoint& g : grid_) s.push_back(g.s);
    for (std::size_t i = 0; i + 1 < grid_.size(); ++i) u.push_back((x[i + 1] - x[i]) / (2.0 * step(i)));
    auto [q, timing] = trajectory(x, u);
    return {std::move(q), std::move(timing), std::move(s), std::move(x), std::move(x_max), passes, 1.0, {}};
  }

 private:
  void check() const {
    limits_.validate(n_);
    if (options_.grid_intervals < 1 || options_.grid_intervals > 10000000) {
      throw InvalidInput("path-min-time: grid_intervals = " + std::to_string(options_.grid_intervals) +
                         " must lie in [1, 1e7]");
    }
    for (const double v : {options_.start_speed, options_.end_speed}) {
      if (!(v >= 0.0) || !std::isfinite(v)) {
        throw InvalidInput("path-min-time: the path speeds at the ends must be >= 0 and finite, got " +
                           std::to_string(v));
      }
    }
    if (options_.robot != nullptr && options_.robot->num_joints() != n_) {
      throw InvalidInput("path-min-time: the path has " + std::to_string(n_) + " joints; robot " +
                         options_.robot->name + " has " + std::to_string(options_.robot->num_joints()));
    }
  }

  bool has_friction() const {
    if (options_.robot == nullptr) return false;
    for (const Link& l : options_.robot->links) {
      if (l.viscous != 0.0 || l.coulomb != 0.0) return true;
    }
    return false;
  }

  double step(std::size_t i) const { return grid_[i + 1].s - grid_[i].s; }

  // The rows of grid point i, with friction evaluated at the path speed `speed`, on the side of the interval that
  // uses them: where the path steps at i, the ending segment's for the interval that ends there (`before`), the
  // starting one's for the interval that starts there (each interval has its own u).
  std::vector<Row> rows(std::size_t i, double speed, bool before) const {
    const GridPoint& g = grid_[i];
    std::vector<Row> r;
    r.reserve(4 * n_ + 2);
    r.push_back({-1.0, 0.0, 0.0});  // x >= 0
    if (std::isfinite(g.x_velocity)) r.push_back({1.0, 0.0, g.x_velocity});
    if (before && g.dq_before.size() > 0) add_side_rows(g, g.dq_before, g.ddq_before, g.a_before, g.b_before, speed, r);
    else add_side_rows(g, g.dq, g.ddq, g.a, g.b, speed, r);
    return r;
  }

  // The acceleration and torque rows of one side of grid point g (q' = dq, q'' = ddq and their a, b).
  void add_side_rows(const GridPoint& g, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                     const Eigen::VectorXd& a, const Eigen::VectorXd& b, double speed, std::vector<Row>& r) const {
    for (int j = 0; j < n_; ++j) {
      const double A = limits_.acceleration[j];
      if (std::isfinite(A)) {
        r.push_back({ddq[j], dq[j], A});
        r.push_back({-ddq[j], -dq[j], A});
      }
    }
    if (options_.robot == nullptr) return;
    for (int j = 0; j < n_; ++j) {
      const double limit = options_.robot->links[j].torque_limit;
      if (!std::isfinite(limit)) continue;
      const double bias = g.c[j] + joint_friction(*options_.robot, j, dq[j] * speed);
      r.push_back({b[j], a[j], limit - bias});
      r.push_back({-b[j], -a[j], limit + bias});
    }
  }

  // The rows of interval i in (x_i, u_i): grid point i's, and grid point i+1's with x_{i+1} = x_i + 2 delta u_i
  // (TOPP-RA's first-order interpolation: the limits hold at both ends of every interval, so that between grid
  // points they are missed only to second order in the step).
  std::vector<Row> interval_rows(std::size_t i, const std::vector<double>& speeds) const {
    std::vector<Row> r = rows(i, speeds[i], false);
    const double twice_step = 2.0 * step(i);
    for (const Row& next : rows(i + 1, speeds[i + 1], true)) {
      r.push_back({next.alpha, next.beta + twice_step * next.alpha, next.gamma});
    }
    return r;
  }

  // K_i for every grid point, from the end: the x_i from which x_{i+1} = x_i + 2 delta u stays controllable.
  std::vector<Interval> backward(const std::vector<double>& speeds) const {
    const std::size_t last = grid_.size() - 1;
    std::vector<Interval> k(grid_.size());
    const double x_end = options_.end_speed * options_.end_speed;
    k[last] = project(rows(last, speeds[last], true), {x_end, x_end});
    if (k[last].empty()) fail(last, speeds[last], "the end speed");
    for (std::size_t i = last; i-- > 0;) {
      std::vector<Row> r = interval_rows(i, speeds);
      const double twice_step = 2.0 * step(i);
      r.push_back({1.0, twice_step, k[i + 1].hi});
      r.push_back({-1.0, -twice_step, -k[i + 1].lo});
      k[i] = project(r, {0.0, INFINITY});
      if (k[i].empty()) fail(i, speeds[i], "the end");
    }
    return k;
  }

  // From the start speed, the largest acceleration that keeps the next point controllable.
  std::vector<double> forward(const std::vector<Interval>& k, const std::vector<double>& speeds) const {
    std::vector<double> x(grid_.size());
    x[0] = options_.start_speed * options_.start_speed;
    const double slack = 1e-9 * (1.0 + k[0].hi);
    if (x[0] > k[0].hi + slack || x[0] < k[0].lo - slack) {
      std::ostringstream m;
      m << "path-min-time: the start speed sdot = " << options_.start_speed
        << " is not controllable: from s = 0 the end is reachable only with sdot in [" << std::sqrt(k[0].lo) << ", "
        << std::sqrt(k[0].hi) << "]";
      throw InvalidInput(m.str());
    }
    for (std::size_t i = 0; i + 1 < grid_.size(); ++i) {
      std::vector<Row> r = interval_rows(i, speeds);
      const double twice_step = 2.0 * step(i);
      r.push_back({1.0, twice_step, k[i + 1].hi});
      const double u = largest_acceleration(r, x[i]);
      x[i + 1] = std::clamp(x[i] + twice_step * u, k[i + 1].lo, k[i + 1].hi);
    }
    return x;
  }

  [[noreturn]] void fail(std::size_t i, double speed, const char* target) const {
    std::ostringstream m;
    m << "path-min-time: the path cannot be followed at s = " << grid_[i].s << " (grid point " << i << " of "
      << grid_.size() - 1 << "): no speed there satisfies the limits and still reaches " << target;
    if (options_.robot != nullptr) {
      for (int j = 0; j < n_; ++j) {  // the torque needed to hold the path at rest, when it is already too much
        const double limit = options_.robot->links[j].torque_limit, hold = std::abs(grid_[i].c[j]);
        if (grid_[i].a[j] == 0.0 && hold > limit) {
          m << "; joint " << j + 1 << " needs |tau| = " << hold << " at rest, over its limit " << limit;
        }
      }
      if (speed > 0.0) m << " (friction evaluated at sdot = " << speed << ")";
    }
    throw InvalidInput(m.str());
  }

  // s(tau) on each grid interval, sigma0 + v tau + u tau^2 / 2, and q(s(tau)) composed from it (timed_path.h).
  std::pair<PiecewisePolynomial, PiecewisePolynomial> trajectory(const std::vector<double>& x,
                                                                 const std::vector<double>& u) const {
    std::vector<double> breaks{0.0}, timing;
    for (std::size_t i = 0; i + 1 < grid_.size(); ++i) {
      const GridPoint& g = grid_[i];
      const double v = std::sqrt(std::max(x[i], 0.0)), v_next = std::sqrt(std::max(x[i + 1], 0.0));
      if (!(v + v_next > 0.0)) {
        std::ostringstream m;
        m << "path-min-time: the path speed is zero on both ends of grid interval " << i << " (s = " << g.s
          << "): the path cannot be followed in finite time";
        throw InvalidInput(m.str());
      }
      breaks.push_back(breaks.back() + 2.0 * step(i) / (v + v_next));
      timing.insert(timing.end(), {g.s, v, 0.5 * u[i]});
    }
    PiecewisePolynomial s_of_t(std::move(breaks), 1, 2, std::move(timing));
    return {compose_timing(path_, s_of_t), std::move(s_of_t)};
  }

  const PiecewisePolynomial& path_;
  const JointLimits& limits_;
  const ParameterisationOptions& options_;
  const int n_;
  std::vector<GridPoint> grid_;
};

}  // namespace

TimeOptimalPath time_optimal_parameterisation(const PiecewisePolynomial& path, const JointLimits& limits,
                                              const ParameterisationOptions& options) {
  return Parameterisation(path, limits, options).solve();
}

}  // namespace trajan
