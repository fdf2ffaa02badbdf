#include "trajan/optimise/smooth_transcription.h"

#include "trajan/core/polynomial.h"
#include "trajan/optimise/block_hessian.h"
#include "trajan/optimise/second_order.h"
#include "trajan/profiles/quintic.h"

#include <ceres/jet.h>


#include <array>
#include <cmath>
#include <limits>

namespace trajan::optimise {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kSlots = 5;  // T_k, v_k, a_k, v_k+1, a_k+1
using Jet = ceres::Jet<double, kSlots>;
using Second = SecondOrder<kSlots>;

// d^order q / dtau^order at tau (order 1..3).
template <typename S>
S derivative(const std::array<S, 6>& c, const S& tau, int order) {
  switch (order) {
    case 1: return c[1] + tau * (2.0 * c[2] + tau * (3.0 * c[3] + tau * (4.0 * c[4] + tau * 5.0 * c[5])));
    case 2: return 2.0 * c[2] + tau * (6.0 * c[3] + tau * (12.0 * c[4] + tau * 20.0 * c[5]));
    default: return 6.0 * c[3] + tau * (24.0 * c[4] + tau * 60.0 * c[5]);
  }
}

// integral_0^T (alpha + beta tau + gamma tau^2)^2 dtau with the jerk alpha + beta tau + gamma tau^2.
template <typename S>
S squared_jerk_integral(const std::array<S, 6>& c, const S& T) {
  const S alpha = 6.0 * c[3], beta = 24.0 * c[4], gamma = 60.0 * c[5];
  return T * (alpha * alpha +
              T * (alpha * beta + T * ((beta * beta + 2.0 * alpha * gamma) / 3.0 +
                                       T * (beta * gamma / 2.0 + T * gamma * gamma / 5.0))));
}

struct LimitRow {
  int segment, joint, order;
  double s;       // normalised time in the segment (for a tracked extremum: where to look for it)
  bool tracked;   // at the interior extremum nearest s instead of at s
};

// The local time of the interior extremum of derivative `order` nearest s T (a root of derivative order + 1 in
// (0, T)); none when the quantity is monotone there (its maximum is then at an end, where fixed points hold it).
std::optional<double> extremum_time(const std::array<double, 6>& c, double T, int order, double s) {
  const std::vector<double> next = polynomial::derivative(c, order + 1);
  std::optional<double> best;
  for (double tau : polynomial::real_roots(next, 0.0, T)) {
    if (!best || std::abs(tau - s * T) < std::abs(*best - s * T)) best = tau;
  }
  return best;
}

class SmoothNlp final : public Nlp {
 public:
  SmoothNlp(const Problem& problem, const SmoothObjective& objective,
            const Checkpoints& checkpoints, const WaypointStates& start)
      : p_(problem),
        objective_(objective),
        n_(problem.num_joints()),
        segments_(static_cast<int>(problem.waypoints.size()) - 1),
        start_(start),
        boundary_{{problem.start_velocity(), problem.start_acceleration()},
                  {problem.goal_velocity(), problem.goal_acceleration()}},
        rows_of_block_(static_cast<std::size_t>(segments_ * n_)) {
    for (int i = 0; i < n_; ++i) jerk_weight_.push_back(jerk_cost_weight(p_.limits.jerk[i]));
    const Eigen::VectorXd* limits[3] = {&p_.limits.velocity, &p_.limits.acceleration, &p_.limits.jerk};
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        for (int order = 1; order <= 3; ++order) {
          if (!std::isfinite((*limits[order - 1])[i])) continue;
          for (double s : checkpoints.fixed[static_cast<std::size_t>(k)]) rows_.push_back({k, i, order, s, false});
        }
      }
    }
    for (const TrackedExtremum& e : checkpoints.tracked) {
      if (std::isfinite((*limits[e.order - 1])[e.joint])) rows_.push_back({e.segment, e.joint, e.order, e.s, true});
    }
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      for (int col : columns(rows_[r].segment, rows_[r].joint)) {
        if (col >= 0) structure_.push_back({static_cast<int>(r), col});
      }
    }
    if (has_duration_row()) {
      for (int k = 0; k < segments_; ++k) structure_.push_back({static_cast<int>(rows_.size()), k});
    }
    // One 5 x 5 Hessian block per (segment, joint); blocks share T_k and the via states.
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) hessian_.add_block(columns(k, i));
    }
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      rows_of_block_[static_cast<std::size_t>(rows_[r].segment * n_ + rows_[r].joint)].push_back(static_cast<int>(r));
    }
  }

  std::vector<std::pair<int, int>> hessian_structure() const override { return hessian_.structure(); }

  Eigen::VectorXd hessian_values(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda) const override {
    std::vector<Eigen::Matrix<double, kSlots, kSlots>> blocks(static_cast<std::size_t>(segments_ * n_));
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        const std::size_t b = static_cast<std::size_t>(k * n_ + i);
        const std::array<Second, 6> c = coefficients<Second>(x, k, i);
        const Second T(x[k], 0);
        blocks[b] =
            sigma * jerk_weight() * jerk_weight_[static_cast<std::size_t>(i)] * squared_jerk_integral(c, T).hessian;
        for (const int r : rows_of_block_[b]) {
          const LimitRow& row = rows_[static_cast<std::size_t>(r)];
          const std::optional<double> extremum = tracked_time(row, x);
          if (!extremum) {
            blocks[b] += lambda[r] * derivative(c, T * row.s, row.order).hessian;
            continue;
          }
          // tau* as a sixth variable; its stationarity eliminated by the Schur complement.
          using Tracked = SecondOrder<kSlots + 1>;
          const std::array<Tracked, 6> ct = coefficients<Tracked>(x, k, i);
          const Tracked tau(*extremum, kSlots);
          const Eigen::Matrix<double, kSlots + 1, kSlots + 1> h = derivative(ct, tau, row.order).hessian;
          Eigen::Matrix<double, kSlots, kSlots> schur = h.topLeftCorner<kSlots, kSlots>();
          if (h(kSlots, kSlots) != 0.0) {
            schur -= h.topRightCorner<kSlots, 1>() * h.bottomLeftCorner<1, kSlots>() / h(kSlots, kSlots);
          }
          blocks[b] += lambda[r] * schur;
        }
      }
    }
    return hessian_.values(blocks);
  }

  int num_variables() const override { return num_state_variables(p_); }
  int num_constraints() const override { return static_cast<int>(rows_.size()) + (has_duration_row() ? 1 : 0); }

  void variable_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo.resize(num_variables());
    hi.resize(num_variables());
    const std::vector<double> times = p_.times();
    for (int k = 0; k < segments_; ++k) {
      if (p_.has_times()) {
        lo[k] = hi[k] = times[static_cast<std::size_t>(k) + 1] - times[static_cast<std::size_t>(k)];
      } else {
        lo[k] = 1e-6;  // [s] a quintic needs a positive duration
        hi[k] = kInfinity;
      }
    }
    for (int w = 1; w < segments_; ++w) {
      const Waypoint& via = p_.waypoints[static_cast<std::size_t>(w)];
      for (int i = 0; i < n_; ++i) {
        const int v = via_state_index(segments_, n_, w, i);
        lo[v] = via.qd ? (*via.qd)[i] : -p_.limits.velocity[i];
        hi[v] = via.qd ? (*via.qd)[i] : p_.limits.velocity[i];
        lo[v + 1] = via.qdd ? (*via.qdd)[i] : -p_.limits.acceleration[i];
        hi[v + 1] = via.qdd ? (*via.qdd)[i] : p_.limits.acceleration[i];
      }
    }
  }

  void constraint_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo.resize(num_constraints());
    hi.resize(num_constraints());
    const Eigen::VectorXd* limits[3] = {&p_.limits.velocity, &p_.limits.acceleration, &p_.limits.jerk};
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const double limit = (*limits[rows_[r].order - 1])[rows_[r].joint];
      lo[static_cast<Eigen::Index>(r)] = -limit;
      hi[static_cast<Eigen::Index>(r)] = limit;
    }
    if (has_duration_row()) lo[num_constraints() - 1] = hi[num_constraints() - 1] = *objective_.duration;
  }

  Eigen::VectorXd initial_point() const override {
    Eigen::VectorXd x = pack_states(p_, start_), lo, hi;
    variable_bounds(lo, hi);
    return x.cwiseMax(lo).cwiseMin(hi);
  }

  double objective(const Eigen::VectorXd& x) const override {
    double jerk = 0.0;
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        const std::array<double, 6> c = coefficients<double>(x, k, i);
        jerk += jerk_weight_[static_cast<std::size_t>(i)] * squared_jerk_integral(c, x[k]);
      }
    }
    return time_weight() * x.head(segments_).sum() + jerk_weight() * jerk;
  }

  Eigen::VectorXd objective_gradient(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(num_variables());
    g.head(segments_).setConstant(time_weight());
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        const std::array<Jet, 6> c = coefficients<Jet>(x, k, i);
        const Jet cost = squared_jerk_integral(c, slot(x[k], 0));
        const std::array<int, kSlots> cols = columns(k, i);
        for (int s = 0; s < kSlots; ++s) {
          if (cols[s] >= 0) g[cols[s]] += jerk_weight() * jerk_weight_[static_cast<std::size_t>(i)] * cost.v[s];
        }
      }
    }
    return g;
  }

  Eigen::VectorXd constraints(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd g(num_constraints());
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const LimitRow& row = rows_[r];
      const std::array<double, 6> c = coefficients<double>(x, row.segment, row.joint);
      g[static_cast<Eigen::Index>(r)] = derivative(c, tracked_time(row, x).value_or(row.s * x[row.segment]), row.order);
    }
    if (has_duration_row()) g[num_constraints() - 1] = x.head(segments_).sum();
    return g;
  }

  std::vector<std::pair<int, int>> jacobian_structure() const override { return structure_; }

  Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd values(static_cast<Eigen::Index>(structure_.size()));
    int nz = 0;
    for (const LimitRow& row : rows_) {
      const std::array<Jet, 6> c = coefficients<Jet>(x, row.segment, row.joint);
      // At a tracked extremum the derivative is the partial one at fixed tau* (envelope theorem).
      const std::optional<double> extremum = tracked_time(row, x);
      const Jet tau = extremum ? Jet(*extremum) : slot(x[row.segment], 0) * row.s;
      const Jet d = derivative(c, tau, row.order);
      const std::array<int, kSlots> cols = columns(row.segment, row.joint);
      for (int s = 0; s < kSlots; ++s) {
        if (cols[s] >= 0) values[nz++] = d.v[s];
      }
    }
    if (has_duration_row()) {
      for (int k = 0; k < segments_; ++k) values[nz++] = 1.0;
    }
    return values;
  }

 private:
  // Where a tracked row's extremum lies now; none for a fixed row, or when the quantity has no interior extremum
  // (the row then holds at s like a fixed one).
  std::optional<double> tracked_time(const LimitRow& row, const Eigen::VectorXd& x) const {
    if (!row.tracked) return std::nullopt;
    return extremum_time(coefficients<double>(x, row.segment, row.joint), x[row.segment], row.order, row.s);
  }

  bool has_duration_row() const { return objective_.duration.has_value() && !p_.has_times(); }
  double time_weight() const { return objective_.duration ? 0.0 : objective_.weight_time; }
  double jerk_weight() const { return objective_.duration ? 1.0 : objective_.weight_jerk; }

  // The variable index of each slot of segment k, joint i (-1: a constant, the start's or goal's state).
  std::array<int, kSlots> columns(int k, int i) const {
    std::array<int, kSlots> cols{k, -1, -1, -1, -1};
    if (k > 0) cols[1] = via_state_index(segments_, n_, k, i), cols[2] = cols[1] + 1;
    if (k + 1 < segments_) cols[3] = via_state_index(segments_, n_, k + 1, i), cols[4] = cols[3] + 1;
    return cols;
  }

  static Jet slot(double value, int s) {
    Jet j(value);
    j.v[s] = 1.0;
    return j;
  }

  template <typename S>
  std::array<S, 6> coefficients(const Eigen::VectorXd& x, int k, int i) const {
    const std::array<int, kSlots> cols = columns(k, i);
    const auto value = [&](int s) -> S {
      double v;
      if (cols[s] >= 0) {
        v = x[cols[s]];
      } else {
        v = boundary_[s < 3 ? 0 : 1][(s - 1) % 2][i];
      }
      if constexpr (std::is_same_v<S, double>) {
        return v;
      } else {
        return S(v, s);
      }
    };
    const double q0 = p_.waypoints[static_cast<std::size_t>(k)].q[i];
    return quintic_coefficients<S>(q0, p_.waypoints[static_cast<std::size_t>(k) + 1].q[i] - q0, value(1), value(3),
                                   value(2), value(4), value(0));
  }

  const Problem& p_;
  SmoothObjective objective_;
  int n_, segments_;
  WaypointStates start_;
  Eigen::VectorXd boundary_[2][2];  // {start, goal} x {velocity, acceleration}
  std::vector<double> jerk_weight_;
  std::vector<LimitRow> rows_;
  std::vector<std::pair<int, int>> structure_;
  BlockHessian<kSlots> hessian_;  // one block per (segment, joint), in that order
  std::vector<std::vector<int>> rows_of_block_;  // the limit rows of each (segment, joint)
};

}  // namespace

std::unique_ptr<Nlp> smooth_nlp(const Problem& problem, const SmoothObjective& objective,
                                const Checkpoints& checkpoints, const WaypointStates& start) {
  return std::make_unique<SmoothNlp>(problem, objective, checkpoints, start);
}

Checkpoints uniform_checkpoints(int segments) {
  std::vector<double> s;
  for (int m = 0; m <= 8; ++m) s.push_back(m / 8.0);
  return {std::vector<std::vector<double>>(static_cast<std::size_t>(segments), s), {}};
}

PiecewisePolynomial quintic_trajectory(const Problem& problem, const WaypointStates& states) {
  const int n = problem.num_joints(), segments = static_cast<int>(problem.waypoints.size()) - 1;
  std::vector<double> breaks{0.0}, coefficients;
  for (int k = 0; k < segments; ++k) {
    const double T = states.durations[static_cast<std::size_t>(k)];
    breaks.push_back(breaks.back() + T);
    for (int i = 0; i < n; ++i) {
      const double q0 = problem.waypoints[static_cast<std::size_t>(k)].q[i];
      const std::array<double, 6> c = quintic_coefficients<double>(
          q0, problem.waypoints[static_cast<std::size_t>(k) + 1].q[i] - q0, states.velocity(k, i),
          states.velocity(k + 1, i), states.acceleration(k, i), states.acceleration(k + 1, i), T);
      coefficients.insert(coefficients.end(), c.begin(), c.end());
    }
  }
  return PiecewisePolynomial(std::move(breaks), n, 5, std::move(coefficients));
}

}  // namespace trajan::optimise
