#include "trajan/optimise/grid_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/optimise/min_time.h"
#include "trajan/optimise/smooth_transcription.h"
#include "trajan/optimise/waypoint_states.h"

namespace trajan::optimise {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Variables: every step's length h_m (equal within a segment, T_k = N h), then every node's (q, v, a) per joint, then
// every step's jerk per joint. Rows: per step and joint the three integration equalities, then per step and joint
// the velocity row -V <= v_m + a_m h_m / 2 <= V (grid_bound.h), then the equalities h_m+1 = h_m within each segment,
// then the tool-speed rows. A step length per step (rather than one T_k in every row of its segment) keeps the KKT
// matrix banded: a shared variable would be a dense row that fills the factorisation in.
class GridNlp final : public Nlp {
 public:
  GridNlp(const Problem& problem, int steps, const PiecewisePolynomial& seed, const std::vector<double>& seed_breaks,
          const GridObjective& objective)
      : p_(problem),
        objective_(objective),
        n_(problem.num_joints()),
        K_(static_cast<int>(problem.waypoints.size()) - 1),
        N_(steps),
        nodes_(K_ * N_ + 1),
        steps_(K_ * N_) {
    build_structure();
    start_ = Eigen::VectorXd::Zero(num_variables());
    for (int k = 0; k < K_; ++k) {
      const double h =
          (seed_breaks[static_cast<std::size_t>(k) + 1] - seed_breaks[static_cast<std::size_t>(k)]) / N_;
      for (int s = 0; s < N_; ++s) start_[k * N_ + s] = h;
      for (int s = 0; s <= N_; ++s) {
        const int m = k * N_ + s;
        const double t = std::min(seed_breaks[static_cast<std::size_t>(k)] + s * h, seed.end_time());
        const Eigen::VectorXd q = seed.value(t), v = seed.derivative(t, 1), a = seed.derivative(t, 2);
        for (int i = 0; i < n_; ++i) {
          start_[q_index(m, i)] = q[i];
          start_[q_index(m, i) + 1] = v[i];
          start_[q_index(m, i) + 2] = a[i];
        }
      }
    }
    for (int m = 0; m + 1 < nodes_; ++m) {
      const double h = start_[m];
      for (int i = 0; i < n_; ++i) {
        const double J = p_.limits.jerk[i];
        start_[j_index(m, i)] = std::clamp((start_[q_index(m + 1, i) + 2] - start_[q_index(m, i) + 2]) / h, -J, J);
      }
    }
    Eigen::VectorXd lo, hi;
    variable_bounds(lo, hi);
    start_ = start_.cwiseMax(lo).cwiseMin(hi);
  }

  int num_variables() const override { return steps_ + 3 * nodes_ * n_ + steps_ * n_; }
  int steps() const { return steps_; }
  int num_constraints() const override { return rows_; }

  void variable_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo = Eigen::VectorXd::Constant(num_variables(), -kInfinity);
    hi = Eigen::VectorXd::Constant(num_variables(), kInfinity);
    const std::vector<double> times = p_.times();
    for (int m = 0; m < steps_; ++m) {
      const auto k = static_cast<std::size_t>(segment_of(m));
      lo[m] = 0.0;
      if (p_.has_times()) {
        lo[m] = hi[m] = (times[k + 1] - times[k]) / N_;
      } else if (k < p_.optimise.min_segment_durations.size()) {
        lo[m] = p_.optimise.min_segment_durations[k] / N_;
      }
    }
    for (int m = 0; m < nodes_; ++m) {
      for (int i = 0; i < n_; ++i) {
        const double A = p_.limits.acceleration[i], V = p_.limits.velocity[i];
        lo[q_index(m, i) + 1] = -V, hi[q_index(m, i) + 1] = V;
        lo[q_index(m, i) + 2] = -A, hi[q_index(m, i) + 2] = A;
        if (m + 1 < nodes_) lo[j_index(m, i)] = -p_.limits.jerk[i], hi[j_index(m, i)] = p_.limits.jerk[i];
      }
    }
    const Eigen::VectorXd v0 = p_.start_velocity(), a0 = p_.start_acceleration(), v1 = p_.goal_velocity(),
                          a1 = p_.goal_acceleration();
    for (int w = 0; w <= K_; ++w) {
      const Waypoint& wp = p_.waypoints[static_cast<std::size_t>(w)];
      const int m = w * N_;
      for (int i = 0; i < n_; ++i) {
        lo[q_index(m, i)] = hi[q_index(m, i)] = wp.q[i];
        std::optional<double> v, a;
        if (w == 0) v = v0[i], a = a0[i];
        if (w == K_) v = v1[i], a = a1[i];
        if (wp.qd) v = (*wp.qd)[i];
        if (wp.qdd) a = (*wp.qdd)[i];
        if (v) lo[q_index(m, i) + 1] = hi[q_index(m, i) + 1] = *v;
        if (a) lo[q_index(m, i) + 2] = hi[q_index(m, i) + 2] = *a;
      }
    }
  }

  void constraint_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo = Eigen::VectorXd::Zero(rows_);
    hi = Eigen::VectorXd::Zero(rows_);
    for (int m = 0; m < steps_; ++m) {
      for (int i = 0; i < n_; ++i) {
        lo[velocity_row(m, i)] = -p_.limits.velocity[i];
        hi[velocity_row(m, i)] = p_.limits.velocity[i];
      }
    }
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const double limit = p_.optimise.via_speed_limits[r].limit;
      lo[tool_row_ + static_cast<int>(r)] = 0.0;
      hi[tool_row_ + static_cast<int>(r)] = limit * limit;
    }
  }

  Eigen::VectorXd initial_point() const override { return start_; }
  // w_t sum_m h_m + w_j sum_m h_m sum_i c_i j_mi^2, c_i = jerk_cost_weight(J_i): the jerk is constant over a step.
  double objective(const Eigen::VectorXd& x) const override {
    double jerk = 0.0;
    for (int m = 0; m < steps_ && objective_.weight_jerk != 0.0; ++m) {
      for (int i = 0; i < n_; ++i) jerk += x[m] * cost_weight(i) * x[j_index(m, i)] * x[j_index(m, i)];
    }
    return objective_.weight_time * x.head(steps_).sum() + objective_.weight_jerk * jerk;
  }
  Eigen::VectorXd objective_gradient(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(num_variables());
    g.head(steps_).setConstant(objective_.weight_time);
    for (int m = 0; m < steps_ && objective_.weight_jerk != 0.0; ++m) {
      for (int i = 0; i < n_; ++i) {
        const double j = x[j_index(m, i)], w = objective_.weight_jerk * cost_weight(i);
        g[m] += w * j * j;
        g[j_index(m, i)] = 2.0 * w * x[m] * j;
      }
    }
    return g;
  }

  Eigen::VectorXd constraints(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd g(rows_);
    for (int m = 0; m < steps_; ++m) {
      const double h = x[m];
      for (int i = 0; i < n_; ++i) {
        const int r = step_row(m, i), s = q_index(m, i), e = q_index(m + 1, i);
        const double q = x[s], v = x[s + 1], a = x[s + 2], j = x[j_index(m, i)];
        g[r] = x[e] - q - h * (v + h * (a / 2.0 + h * j / 6.0));
        g[r + 1] = x[e + 1] - v - h * (a + h * j / 2.0);
        g[r + 2] = x[e + 2] - a - h * j;
        g[velocity_row(m, i)] = v + a * h / 2.0;
      }
    }
    for (int m = 0; m < steps_; ++m) {
      if (m % N_ != N_ - 1) g[equal_row_ + m - m / N_] = x[m + 1] - x[m];
    }
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      g[tool_row_ + static_cast<int>(r)] =
          (p_.optimise.via_speed_limits[r].jacobian * via_velocity(x, r)).squaredNorm();
    }
    return g;
  }

  std::vector<std::pair<int, int>> jacobian_structure() const override { return jacobian_; }

  Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd values(static_cast<Eigen::Index>(jacobian_.size()));
    int nz = 0;
    for (int m = 0; m < steps_; ++m) {
      const double h = x[m];
      for (int i = 0; i < n_; ++i) {
        const int s = q_index(m, i);
        const double v = x[s + 1], a = x[s + 2], j = x[j_index(m, i)];
        // q row: q', q, v, a, j, h
        for (const double d : {1.0, -1.0, -h, -h * h / 2.0, -h * h * h / 6.0, -(v + h * a + h * h * j / 2.0)}) {
          values[nz++] = d;
        }
        // v row: v', v, a, j, h
        for (const double d : {1.0, -1.0, -h, -h * h / 2.0, -(a + h * j)}) values[nz++] = d;
        // a row: a', a, j, h
        for (const double d : {1.0, -1.0, -h, -j}) values[nz++] = d;
        // velocity row: v, a, h
        for (const double d : {1.0, h / 2.0, a / 2.0}) values[nz++] = d;
      }
    }
    for (int m = 0; m < steps_; ++m) {
      if (m % N_ == N_ - 1) continue;
      values[nz++] = 1.0;
      values[nz++] = -1.0;
    }
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const Eigen::MatrixXd& J = p_.optimise.via_speed_limits[r].jacobian;
      const Eigen::VectorXd gradient = 2.0 * J.transpose() * (J * via_velocity(x, r));
      for (int i = 0; i < n_; ++i) values[nz++] = gradient[i];
    }
    return values;
  }

  std::vector<std::pair<int, int>> hessian_structure() const override { return hessian_; }

  // Second derivatives: q row -(h v + h^2 a / 2 + h^3 j / 6): d2/dh2 = -(a + h j), d2/dhdv = -1, d2/dhda = -h,
  // d2/dhdj = -h^2 / 2; v row -(h a + h^2 j / 2): -j, -1 (a), -h (j); a row -h j: -1 (j); velocity row a h / 2:
  // 1/2 (a); tool rows |Jv|^2: 2 J^T J; the objective's jerk term w c h j^2: 2 w c h (j, j), 2 w c j (j, h).
  Eigen::VectorXd hessian_values(const Eigen::VectorXd& x, double sigma,
                                 const Eigen::VectorXd& lambda) const override {
    Eigen::VectorXd values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hessian_.size()));
    for (int m = 0; m < steps_; ++m) {
      const double h = x[m];
      for (int i = 0; i < n_; ++i) {
        const int r = step_row(m, i), s = q_index(m, i);
        const double a = x[s + 2], j = x[j_index(m, i)];
        const double lq = lambda[r], lv = lambda[r + 1], la = lambda[r + 2], lpeak = lambda[velocity_row(m, i)];
        const int base = hessian_step_[static_cast<std::size_t>(m * n_ + i)];  // entries (v,h), (a,h), (j,h)
        values[base] += -lq;
        values[base + 1] += -lq * h - lv + lpeak / 2.0;
        values[base + 2] += -lq * h * h / 2.0 - lv * h - la;
        values[m] += -lq * (a + h * j) - lv * j;  // (h, h): the first `steps_` entries
        if (objective_.weight_jerk != 0.0) {
          const double w = sigma * objective_.weight_jerk * cost_weight(i);
          values[base + 2] += 2.0 * w * j;
          values[hessian_jerk_ + m * n_ + i] += 2.0 * w * h;
        }
      }
    }
    int nz = hessian_tool_;
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const Eigen::MatrixXd JtJ = 2.0 * lambda[tool_row_ + static_cast<int>(r)] *
                                  p_.optimise.via_speed_limits[r].jacobian.transpose() *
                                  p_.optimise.via_speed_limits[r].jacobian;
      for (int i = 0; i < n_; ++i) {
        for (int c = 0; c <= i; ++c) values[nz++] = JtJ(i, c);
      }
    }
    return values;
  }

  // The velocities and accelerations at the waypoint nodes and the segment durations.
  WaypointStates waypoint_states(const Eigen::VectorXd& x) const {
    WaypointStates w{std::vector<double>(static_cast<std::size_t>(K_), 0.0), Eigen::MatrixXd(K_ + 1, n_),
                     Eigen::MatrixXd(K_ + 1, n_)};
    for (int m = 0; m < steps_; ++m) w.durations[static_cast<std::size_t>(segment_of(m))] += x[m];
    for (int k = 0; k <= K_; ++k) {
      for (int i = 0; i < n_; ++i) {
        w.velocity(k, i) = x[q_index(k * N_, i) + 1];
        w.acceleration(k, i) = x[q_index(k * N_, i) + 2];
      }
    }
    return w;
  }

  // The grid optimum as a piecewise cubic: every step starts on its node's state.
  PiecewisePolynomial trajectory(const Eigen::VectorXd& x) const {
    std::vector<double> breaks{0.0}, coefficients;
    for (int m = 0; m < steps_; ++m) {
      breaks.push_back(breaks.back() + x[m]);
      for (int i = 0; i < n_; ++i) {
        const int s = q_index(m, i);
        for (const double c : {x[s], x[s + 1], x[s + 2] / 2.0, x[j_index(m, i)] / 6.0}) coefficients.push_back(c);
      }
    }
    return PiecewisePolynomial(std::move(breaks), n_, 3, std::move(coefficients));
  }

 private:
  int q_index(int m, int i) const { return steps_ + (m * n_ + i) * 3; }
  int j_index(int m, int i) const { return steps_ + 3 * nodes_ * n_ + m * n_ + i; }
  // The integration rows of step m for joint i (q, v, a), each step's and joint's velocity row after all of them.
  int step_row(int m, int i) const { return (m * n_ + i) * 3; }
  int velocity_row(int m, int i) const { return 3 * steps_ * n_ + m * n_ + i; }
  int segment_of(int step) const { return std::min(step / N_, K_ - 1); }
  double cost_weight(int i) const { return jerk_cost_weight(p_.limits.jerk[i]); }
  Eigen::VectorXd via_velocity(const Eigen::VectorXd& x, std::size_t r) const {
    Eigen::VectorXd v(n_);
    for (int i = 0; i < n_; ++i) v[i] = x[q_index(p_.optimise.via_speed_limits[r].waypoint * N_, i) + 1];
    return v;
  }

  void build_structure() {
    for (int m = 0; m < steps_; ++m) {
      const int T = m;  // the step's length
      for (int i = 0; i < n_; ++i) {
        const int r = step_row(m, i), s = q_index(m, i), e = q_index(m + 1, i), j = j_index(m, i);
        for (const int c : {e, s, s + 1, s + 2, j, T}) jacobian_.push_back({r, c});
        for (const int c : {e + 1, s + 1, s + 2, j, T}) jacobian_.push_back({r + 1, c});
        for (const int c : {e + 2, s + 2, j, T}) jacobian_.push_back({r + 2, c});
        for (const int c : {s + 1, s + 2, T}) jacobian_.push_back({velocity_row(m, i), c});
      }
    }
    int row = velocity_row(steps_, 0);
    equal_row_ = row;
    for (int m = 0; m < steps_; ++m, ++row) {
      if (m % N_ == N_ - 1) {
        --row;
        continue;
      }
      jacobian_.push_back({row, m + 1});
      jacobian_.push_back({row, m});
    }
    tool_row_ = row;
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r, ++row) {
      const int node = p_.optimise.via_speed_limits[r].waypoint * N_;
      for (int i = 0; i < n_; ++i) jacobian_.push_back({row, q_index(node, i) + 1});
    }
    rows_ = row;
    for (int m = 0; m < steps_; ++m) hessian_.push_back({m, m});
    for (int m = 0; m < steps_; ++m) {
      for (int i = 0; i < n_; ++i) {
        const int s = q_index(m, i), T = m;
        hessian_step_.push_back(static_cast<int>(hessian_.size()));
        for (const int c : {s + 1, s + 2, j_index(m, i)}) hessian_.push_back({c, T});
      }
    }
    // (j, j) only with a jerk weight: the bound's KKT structure stays as it was (its factorisation is what the
    // optimiser's seed grid and the bound test's figures were measured with).
    hessian_jerk_ = static_cast<int>(hessian_.size());
    for (int m = 0; m < steps_ && objective_.weight_jerk != 0.0; ++m) {
      for (int i = 0; i < n_; ++i) hessian_.push_back({j_index(m, i), j_index(m, i)});
    }
    hessian_tool_ = static_cast<int>(hessian_.size());
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const int node = p_.optimise.via_speed_limits[r].waypoint * N_;
      for (int i = 0; i < n_; ++i) {
        for (int c = 0; c <= i; ++c) hessian_.push_back({q_index(node, i) + 1, q_index(node, c) + 1});
      }
    }
  }

  const Problem& p_;
  GridObjective objective_;
  int n_, K_, N_, nodes_, steps_;
  Eigen::VectorXd start_;
  std::vector<std::pair<int, int>> jacobian_, hessian_;
  std::vector<int> hessian_step_;
  int hessian_jerk_ = 0, hessian_tool_ = 0, equal_row_ = 0, tool_row_ = 0, rows_ = 0;
};

// Every step of the grid trajectory starts on its node's state (GridNlp::trajectory), so where the integration rows
// hold only to the solver's tolerance its positions jump at the steps. Between waypoints 1e-7 rad apart Ipopt's
// 100-step optimum moved the joints by those jumps alone, in 3e-9 s where 0.04 s are needed (found by a random search
// of `--verify`). So per segment and joint the jumps may carry at most kJumpShare of the joint's travel in it, or the
// waypoints' own tolerance (kWaypointTolerance) where it does not move. Measured on the tests' 20 random problems:
// at most 4e-8 of the travel in the 20-step start (trajan's interior point to 1e-6), 4e-11 at 100 steps (Ipopt).
constexpr double kJumpShare = 1e-6;

// The first joint and segment whose positions jump by more than that, as a reason, or an empty string.
std::string position_jumps(const PiecewisePolynomial& t, const Problem& problem, int steps_per_segment) {
  const std::vector<double>& breaks = t.breaks();
  const int steps = t.num_segments();
  for (int first = 0, k = 0; first < steps; first += steps_per_segment, ++k) {
    const int end = std::min(steps, first + steps_per_segment);
    Eigen::VectorXd jumps = Eigen::VectorXd::Zero(problem.num_joints()), travel = jumps;
    for (int m = first; m < end; ++m) {
      const Eigen::VectorXd leaves = t.derivative_on_segment(m, breaks[m + 1], 0);
      travel += (leaves - t.derivative_on_segment(m, breaks[m], 0)).cwiseAbs();
      if (m + 1 < steps) jumps += (t.derivative_on_segment(m + 1, breaks[m + 1], 0) - leaves).cwiseAbs();
    }
    const double position = problem.waypoints[static_cast<std::size_t>(k)].q.cwiseAbs().maxCoeff();
    for (int i = 0; i < problem.num_joints(); ++i) {
      if (jumps[i] > std::max(kJumpShare * travel[i], kWaypointTolerance * std::max(1.0, position))) {
        std::ostringstream why;
        why << "joint " << i + 1 << " jumps by " << jumps[i] << " between the steps of segment " << k
            << ", where it moves " << travel[i] << " (the grid's integration holds only to the solver's tolerance)";
        return why.str();
      }
    }
  }
  return "";
}

// Why the grid trajectory is not a feasible trajectory of the problem, or an empty string.
std::string check_trajectory(const PiecewisePolynomial& t, const Problem& problem, int steps_per_segment) {
  const TrajectorySummary s = summarise(t, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
  std::ostringstream why;
  if (s.max_violation > 1e-8) why << "a limit is exceeded by " << s.max_violation * 100 << " % at its exact extrema";
  if (const std::string jumps = position_jumps(t, problem, steps_per_segment); !jumps.empty()) {
    why << (why.tellp() > 0 ? "; " : "") << jumps;
  }
  // The waypoints at the nodes as the optimiser's verification reads them (within 1e-9 of their positions, or of
  // the distance travelled): the position rows hold only to the solver's absolute tolerance, which between
  // waypoints 1e-6 rad apart is a tenth of the motion (an acceptable-level Ipopt iterate through them in 3e-9 s
  // where 0.54 s are needed).
  if (!find_states_along(t, problem)) why << (why.tellp() > 0 ? "; " : "") << "a waypoint is missed";
  return why.str();
}

}  // namespace

int ramp_resolving_steps(const Problem& problem, double longest_segment) {
  double shortest_ramp = kInfinity;
  for (int i = 0; i < problem.num_joints(); ++i) {
    shortest_ramp = std::min(shortest_ramp, problem.limits.acceleration[i] / problem.limits.jerk[i]);
  }
  return static_cast<int>(std::min(std::ceil(longest_segment / shortest_ramp), 1e9));
}

const GridBound& better_bound(const GridBound& first, const GridBound& second) {
  return first.feasible && (!second.feasible || first.duration <= second.duration) ? first : second;
}

GridBound grid_bound(const Problem& problem, int steps_per_segment, const NlpOptions& options) {
  check_jerk_limited_problem(problem);
  return grid_bound(problem, steps_per_segment, options, jerk_limited_trajectory(problem, stopping_states(problem)));
}

GridBound grid_bound(const Problem& problem, int steps_per_segment, const NlpOptions& options,
                     const PiecewisePolynomial& start) {
  return grid_optimum(problem, steps_per_segment, options, start, GridObjective{});
}

namespace {

std::unique_ptr<GridNlp> make_grid_nlp(const Problem& problem, int steps_per_segment, const PiecewisePolynomial& start,
                                       const GridObjective& objective) {
  if (steps_per_segment < 1) {
    throw InvalidInput("the grid bound needs at least one step per segment, got " + std::to_string(steps_per_segment));
  }
  check_jerk_limited_problem(problem);
  std::vector<double> seed_breaks{start.start_time()};
  for (const double T : states_along(start, problem).durations) seed_breaks.push_back(seed_breaks.back() + T);
  return std::make_unique<GridNlp>(problem, steps_per_segment, start, seed_breaks, objective);
}

}  // namespace

std::unique_ptr<Nlp> grid_nlp(const Problem& problem, int steps_per_segment, const PiecewisePolynomial& start,
                              const GridObjective& objective) {
  return make_grid_nlp(problem, steps_per_segment, start, objective);
}

GridBound grid_optimum(const Problem& problem, int steps_per_segment, const NlpOptions& options,
                       const PiecewisePolynomial& start, const GridObjective& objective) {
  const std::unique_ptr<GridNlp> grid = make_grid_nlp(problem, steps_per_segment, start, objective);
  const GridNlp& nlp = *grid;
  // Ipopt unless the backend asked is trajan's interior point (the optimiser's grid start): the grid NLP is large and
  // sparse, and NLopt's SLSQP works on dense matrices.
  // The adaptive barrier: measured on the 20 random problems of the tests at 100 steps, 1,937 -> 1,153 iterations
  // in all, every bound the same within 1.5e-8 relative. MUMPS's diagonal scaling (nlp.h): the bound tests
  // 24.8 -> 17.5 s, `--verify` on the default problem 4.4 -> 2.4 s (the same bound).
  NlpOptions grid_options = options;
  grid_options.adaptive_barrier = true;
  grid_options.diagonal_scaling = true;
  NlpResult solved = options.backend == "interior-point" ? solve_with_interior_point(nlp, options)
                                                         : solve_with_ipopt(nlp, grid_options);
  GridBound b{solved.x.head(nlp.steps()).sum(), nlp.waypoint_states(solved.x), nlp.trajectory(solved.x), solved,
              false, {}};
  if (b.solver.max_violation > 1e-7) {
    std::ostringstream why;
    why << "the grid problem was not solved (" << b.solver.status << ", constraint violation " << b.solver.max_violation
        << ")";
    b.infeasibility = why.str();
  } else {
    b.infeasibility = check_trajectory(b.trajectory, problem, steps_per_segment);
  }
  b.feasible = b.infeasibility.empty();
  return b;
}

}  // namespace trajan::optimise
