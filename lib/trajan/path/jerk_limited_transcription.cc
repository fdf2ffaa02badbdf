#include "trajan/path/jerk_limited_transcription.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "trajan/dynamics/inverse_dynamics.h"

namespace trajan {

JerkLimitedTranscription::JerkLimitedTranscription(const std::vector<GridPoint>& grid, const JointLimits& limits,
                                                   const Robot* robot, Seed seed)
    : grid_(grid), limits_(limits), robot_(robot), seed_(std::move(seed)), n_(static_cast<int>(grid[0].q.size())),
      intervals_(static_cast<int>(grid.size()) - 1) {
  for (int i = 0; i < intervals_; ++i) {
    rows_.push_back({Kind::position, i, -1});
    rows_.push_back({Kind::speed, i, -1});
    rows_.push_back({Kind::mid_speed, i, -1});
  }
  for (int i = 0; i <= intervals_; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (std::isfinite(limits_.acceleration[j])) rows_.push_back({Kind::acceleration, i, j});
      if (robot_ != nullptr && std::isfinite(robot_->links[j].torque_limit)) rows_.push_back({Kind::torque, i, j});
    }
  }
  for (int i = 0; i < intervals_; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (!std::isfinite(limits_.jerk[j])) continue;
      rows_.push_back({Kind::jerk_start, i, j});
      rows_.push_back({Kind::jerk_end, i, j});
    }
  }
  for (const double x : seed_.x) speed_scale_ = std::max(speed_scale_, std::sqrt(x));
}

double JerkLimitedTranscription::mid_speed_bound(int i) const {
  return std::sqrt(std::min(grid_[i].x_velocity, grid_[i + 1].x_velocity));
}

double JerkLimitedTranscription::seed_acceleration(int i) const {
  return (seed_.x[i + 1] - seed_.x[i]) / (2.0 * step(i));
}

void JerkLimitedTranscription::variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.setZero(num_variables());
  upper.setConstant(num_variables(), INFINITY);
  for (int i = 0; i <= intervals_; ++i) {
    upper[v(i)] = std::sqrt(grid_[i].x_velocity);
    lower[w(i)] = -INFINITY;
  }
  upper[v(0)] = upper[v(intervals_)] = 0.0;  // from rest to rest
  lower[w(0)] = upper[w(0)] = lower[w(intervals_)] = upper[w(intervals_)] = 0.0;
  for (int i = 0; i < intervals_; ++i) lower[h(i)] = 0.5 * seed_.durations[i];
}

void JerkLimitedTranscription::constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  lower.resize(num_constraints());
  upper.resize(num_constraints());
  for (int r = 0; r < num_constraints(); ++r) {
    const Row& c = rows_[r];
    lower[r] = -1.0, upper[r] = 1.0;
    if (c.kind == Kind::position || c.kind == Kind::speed) lower[r] = upper[r] = 0.0;
    if (c.kind == Kind::mid_speed) {  // divided by the bound where it is finite, else by TOPP-RA's top speed
      lower[r] = 0.0;
      upper[r] = std::isfinite(mid_speed_bound(c.i)) ? 1.0 : INFINITY;
    }
    if (c.kind == Kind::torque) {  // (a w + b v^2 + friction) / tau_max within (+-tau_max - c) / tau_max
      const double limit = robot_->links[c.joint].torque_limit, bias = grid_[c.i].c[c.joint];
      lower[r] = (-limit - bias) / limit, upper[r] = (limit - bias) / limit;
    }
  }
}

Eigen::VectorXd JerkLimitedTranscription::initial_point() const {
  // TOPP-RA's speeds and durations, its accelerations averaged onto the grid points (which breaks the jerk limits it
  // knows nothing of: Ipopt restores them).
  Eigen::VectorXd z(num_variables());
  for (int i = 0; i <= intervals_; ++i) {
    z[v(i)] = std::sqrt(std::max(seed_.x[i], 0.0));
    const double before = i > 0 ? seed_acceleration(i - 1) : 0.0, after = i < intervals_ ? seed_acceleration(i) : 0.0;
    z[w(i)] = 0.5 * (before + after);
  }
  z[w(0)] = z[w(intervals_)] = 0.0;
  for (int i = 0; i < intervals_; ++i) z[h(i)] = seed_.durations[i];
  return z;
}

double JerkLimitedTranscription::objective(const Eigen::VectorXd& z) const { return z.tail(intervals_).sum(); }

Eigen::VectorXd JerkLimitedTranscription::objective_gradient(const Eigen::VectorXd& z) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(z.size());
  g.tail(intervals_).setOnes();
  return g;
}

Eigen::VectorXd JerkLimitedTranscription::constraints(const Eigen::VectorXd& z) const {
  Eigen::VectorXd g(num_constraints());
  for (int r = 0; r < num_constraints(); ++r) g[r] = evaluate(rows_[r], z, nullptr);
  return g;
}

std::array<int, 5> JerkLimitedTranscription::columns(const Row& r) const {
  const int i = r.i;
  if (r.kind == Kind::acceleration || r.kind == Kind::torque) return {v(i), w(i), -1, -1, -1};
  return {v(i), v(i + 1), w(i), w(i + 1), h(i)};
}

std::array<int, 6> JerkLimitedTranscription::hessian_entries(const Row& r) const {
  const int i = r.i;
  switch (r.kind) {
    case Kind::position:
    case Kind::speed:
    case Kind::mid_speed:
      return {interval_entry(i, 0), interval_entry(i, 1), interval_entry(i, 2), interval_entry(i, 3), -1, -1};
    case Kind::acceleration:
    case Kind::torque: return {point_entry(i, 0), -1, -1, -1, -1, -1};
    case Kind::jerk_start:
    case Kind::jerk_end: {
      const int p = r.kind == Kind::jerk_start ? i : i + 1;
      return {point_entry(p, 0), point_entry(p, 1), interval_entry(i, 1), interval_entry(i, 2), interval_entry(i, 3),
              -1};
    }
  }
  return {-1, -1, -1, -1, -1, -1};
}

std::vector<std::pair<int, int>> JerkLimitedTranscription::jacobian_structure() const {
  std::vector<std::pair<int, int>> s;
  for (int r = 0; r < num_constraints(); ++r) {
    for (const int column : columns(rows_[r])) {
      if (column >= 0) s.emplace_back(r, column);
    }
  }
  return s;
}

Eigen::VectorXd JerkLimitedTranscription::jacobian_values(const Eigen::VectorXd& z) const {
  Eigen::VectorXd values(static_cast<Eigen::Index>(5 * rows_.size()));
  Eigen::Index count = 0;
  for (const Row& r : rows_) {
    Derivatives d;
    evaluate(r, z, &d);
    const std::array<int, 5> c = columns(r);
    for (int k = 0; k < 5; ++k) {
      if (c[k] >= 0) values[count++] = d.first[k];
    }
  }
  return values.head(count);
}

std::vector<std::pair<int, int>> JerkLimitedTranscription::hessian_structure() const {
  std::vector<std::pair<int, int>> s;
  for (int i = 0; i <= intervals_; ++i) s.insert(s.end(), {{v(i), v(i)}, {w(i), v(i)}});
  for (int i = 0; i < intervals_; ++i) s.insert(s.end(), {{h(i), v(i)}, {h(i), w(i)}, {h(i), w(i + 1)}, {h(i), h(i)}});
  return s;
}

Eigen::VectorXd JerkLimitedTranscription::hessian_values(const Eigen::VectorXd& z, double, const Eigen::VectorXd& lambda) const {
  // The objective is linear: only the rows contribute.
  Eigen::VectorXd values = Eigen::VectorXd::Zero(2 * (intervals_ + 1) + 4 * intervals_);
  for (int r = 0; r < num_constraints(); ++r) {
    if (lambda[r] == 0.0) continue;
    Derivatives d;
    evaluate(rows_[r], z, &d);
    const std::array<int, 6> e = hessian_entries(rows_[r]);
    for (int k = 0; k < 6; ++k) {
      if (e[k] >= 0) values[e[k]] += lambda[r] * d.second[k];
    }
  }
  return values;
}

double JerkLimitedTranscription::evaluate(const Row& r, const Eigen::VectorXd& z, Derivatives* d) const {
  const int i = r.i, j = r.joint;
  switch (r.kind) {
    case Kind::position: {  // the cubic's advance in s, relative to the interval's length
      const double v0 = z[v(i)], w0 = z[w(i)], w1 = z[w(i + 1)], t = z[h(i)], k = 1.0 / step(i);
      if (d) {
        d->first = {t * k, 0.0, t * t / 3.0 * k, t * t / 6.0 * k, (v0 + 2.0 * w0 * t / 3.0 + w1 * t / 3.0) * k};
        d->second = {k, 2.0 * t / 3.0 * k, t / 3.0 * k, (2.0 * w0 / 3.0 + w1 / 3.0) * k, 0.0, 0.0};
      }
      return (v0 * t + w0 * t * t / 3.0 + w1 * t * t / 6.0) * k - 1.0;
    }
    case Kind::speed: {  // the cubic's change of sdot, relative to TOPP-RA's top speed
      const double v0 = z[v(i)], v1 = z[v(i + 1)], w0 = z[w(i)], w1 = z[w(i + 1)], t = z[h(i)];
      const double k = 1.0 / speed_scale_;
      if (d) {
        d->first = {-k, k, -0.5 * t * k, -0.5 * t * k, -0.5 * (w0 + w1) * k};
        d->second = {0.0, -0.5 * k, -0.5 * k, 0.0, 0.0, 0.0};
      }
      return (v1 - v0 - 0.5 * (w0 + w1) * t) * k;
    }
    case Kind::mid_speed: {  // sdot(h / 2) = sdot_i + (3 sddot_i + sddot_{i+1}) h / 8
      const double v0 = z[v(i)], w0 = z[w(i)], w1 = z[w(i + 1)], t = z[h(i)], bound = mid_speed_bound(i);
      const double k = 1.0 / (std::isfinite(bound) ? bound : speed_scale_);
      if (d) {
        d->first = {k, 0.0, 3.0 * t / 8.0 * k, t / 8.0 * k, (3.0 * w0 + w1) / 8.0 * k};
        d->second = {0.0, 3.0 / 8.0 * k, 1.0 / 8.0 * k, 0.0, 0.0, 0.0};
      }
      return (v0 + (3.0 * w0 + w1) * t / 8.0) * k;
    }
    case Kind::acceleration: {  // q' sddot + q'' sdot^2
      const GridPoint& g = grid_[i];
      const double s = z[v(i)], u = z[w(i)], k = 1.0 / limits_.acceleration[j];
      if (d) {
        d->first = {2.0 * g.ddq[j] * s * k, g.dq[j] * k, 0.0, 0.0, 0.0};
        d->second = {2.0 * g.ddq[j] * k, 0.0, 0.0, 0.0, 0.0, 0.0};
      }
      return (g.dq[j] * u + g.ddq[j] * s * s) * k;
    }
    case Kind::torque: {  // a sddot + b sdot^2 + friction(q' sdot); c is in the bounds
      const GridPoint& g = grid_[i];
      const double s = z[v(i)], u = z[w(i)], k = 1.0 / robot_->links[j].torque_limit, p = g.dq[j];
      if (d) {
        const FrictionSlope f = joint_friction_slope(*robot_, j, p * s);
        d->first = {(2.0 * g.b[j] * s + f.first * p) * k, g.a[j] * k, 0.0, 0.0, 0.0};
        d->second = {(2.0 * g.b[j] + f.second * p * p) * k, 0.0, 0.0, 0.0, 0.0, 0.0};
      }
      return (g.a[j] * u + g.b[j] * s * s + joint_friction(*robot_, j, p * s)) * k;
    }
    case Kind::jerk_start:
    case Kind::jerk_end: {  // q' (w1 - w0) / h + 3 q'' sdot sddot + q''' sdot^3 at the interval's start or end
      const bool start = r.kind == Kind::jerk_start;
      const GridPoint& g = grid_[start ? i : i + 1];
      const double w0 = z[w(i)], w1 = z[w(i + 1)], t = z[h(i)];
      const double s = z[v(start ? i : i + 1)], u = start ? w0 : w1, k = 1.0 / limits_.jerk[j];
      const double p = g.dq[j], pp = g.ddq[j], ppp = g.dddq[j];
      if (d) {
        const double by_speed = (3.0 * pp * u + 3.0 * ppp * s * s) * k, by_own = 3.0 * pp * s * k;
        d->first = {start ? by_speed : 0.0, start ? 0.0 : by_speed, -p / t * k + (start ? by_own : 0.0),
                    p / t * k + (start ? 0.0 : by_own), -p * (w1 - w0) / (t * t) * k};
        // (s, s), (u, s), (h, w0), (h, w1), (h, h)
        d->second = {6.0 * ppp * s * k, 3.0 * pp * k, p / (t * t) * k, -p / (t * t) * k,
                     2.0 * p * (w1 - w0) / (t * t * t) * k, 0.0};
      }
      return (p * (w1 - w0) / t + 3.0 * pp * s * u + ppp * s * s * s) * k;
    }
  }
  return 0.0;
}

}  // namespace trajan
