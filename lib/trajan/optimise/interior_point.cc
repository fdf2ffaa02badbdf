// A primal-dual interior point for sparse NLPs with an exact Hessian (nlp.h), on Eigen's sparse LDL^T.
//
// Why not Ipopt here: on the grid transcriptions of grid_bound.h, whose KKT matrices are banded with tiny fronts,
// MUMPS's per-front overhead was most of each Ipopt iteration (the benchmark's 10-via seed grid: about 17 ms of an
// iteration's 24 ms, where Eigen's SimplicialLDLT factors the same matrix in 0.83 ms), and Ipopt's fixed cost per
// iteration dominates small grids. The algorithm is Ipopt's (Waechter & Biegler, Math. Program. 106, 2006) reduced
// to what those NLPs need:
//  - inequality rows g_lo < g(x) < g_hi get slacks s (g(x) - s = 0, g_lo <= s <= g_hi); fixed variables stay fixed;
//  - the barrier problem min f - mu sum log(bound distances) s.t. c(y) = 0, y = (x, s), by Newton steps on
//      [ W + Sigma + delta_w I   A^T       ] [ dy      ]     [ grad phi_mu + A^T lambda ]
//      [ A                       -delta_c I ] [ dlambda ] = - [ c                         ],
//    Sigma = z_L / (y - l) + z_U / (u - y), factored by SimplicialLDLT (AMD ordering, no pivoting). delta_c = 1e-8
//    keeps the matrix quasi-definite; delta_w is raised until D has exactly as many negative entries as there are
//    constraints (the inertia of a step that descends), as Ipopt's inertia correction does;
//  - fraction to the boundary tau = max(0.99, 1 - mu); a filter line search on (||c||_1, phi_mu) with Ipopt's
//    switching condition and Armijo rule, without second-order corrections or a restoration phase (where no trial
//    point is acceptable only the bound multipliers move; after kMaxFailedSearches such steps in a row the solve
//    ends with Line_Search_Failed);
//  - the constraint multipliers lambda move by the bound multipliers' step (Ipopt's alpha_for_y = dual): by the
//    primal step they grew until the inertia correction dominated (the default problem's seed grid 332 iterations
//    instead of 55, the 40 random problems' 100-step grids 4,013 instead of 2,911);
//  - the monotone barrier update mu <- max(tol / 10, min(mu / 5, mu^1.5)) once the barrier problem is solved to
//    10 mu, from mu = 0.1; the bound multipliers kept within a factor 1e10 of mu / distance.
// It stops when the scaled KKT error (Ipopt's E_0) is below options.tolerance and the constraints hold within
// options.constraint_tolerance, as Ipopt does; there is no acceptable level.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include "trajan/optimise/nlp.h"

namespace trajan::optimise {
namespace {

constexpr double kInitialBarrier = 0.1;
constexpr double kBoundPush = 1e-2;          // Ipopt's bound_push and bound_frac
constexpr double kConstraintRegularisation = 1e-8;
constexpr double kMultiplierSafeguard = 1e10;  // Ipopt's kappa_Sigma
constexpr double kFilterMargin = 1e-5;         // gamma_theta
constexpr double kFilterObjectiveMargin = 1e-8;  // gamma_phi
constexpr double kArmijo = 1e-4;
constexpr double kSmallestStep = 1e-12;
constexpr int kMaxFailedSearches = 50;  // in a row

// The NLP with slacks: y = (x, s), every row an equality c(y) = 0, bounds l <= y <= u.
class SlackForm {
 public:
  explicit SlackForm(const Nlp& nlp) : nlp_(nlp), n_(nlp.num_variables()), m_(nlp.num_constraints()) {
    Eigen::VectorXd xl, xu;
    nlp.variable_bounds(xl, xu);
    nlp.constraint_bounds(row_lo_, row_hi_);
    slack_.assign(static_cast<std::size_t>(m_), -1);
    int slacks = 0;
    for (int r = 0; r < m_; ++r) {
      if (row_lo_[r] < row_hi_[r]) slack_[static_cast<std::size_t>(r)] = n_ + slacks++;
    }
    size_ = n_ + slacks;
    lower_.resize(size_);
    upper_.resize(size_);
    lower_.head(n_) = xl;
    upper_.head(n_) = xu;
    for (int r = 0; r < m_; ++r) {
      if (const int s = slack(r); s >= 0) lower_[s] = row_lo_[r], upper_[s] = row_hi_[r];
    }
    jacobian_ = nlp.jacobian_structure();
    hessian_ = nlp.hessian_structure();
  }

  int size() const { return size_; }
  int rows() const { return m_; }
  int variables() const { return n_; }
  int slack(int row) const { return slack_[static_cast<std::size_t>(row)]; }
  bool fixed(int i) const { return lower_[i] == upper_[i]; }
  bool has_lower(int i) const { return !fixed(i) && std::isfinite(lower_[i]); }
  bool has_upper(int i) const { return !fixed(i) && std::isfinite(upper_[i]); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const std::vector<std::pair<int, int>>& jacobian() const { return jacobian_; }
  const std::vector<std::pair<int, int>>& hessian() const { return hessian_; }

  Eigen::VectorXd constraints(const Eigen::VectorXd& y) const {
    Eigen::VectorXd c = nlp_.constraints(y.head(n_));
    for (int r = 0; r < m_; ++r) c[r] -= slack(r) >= 0 ? y[slack(r)] : row_lo_[r];
    return c;
  }
  // A^T v for the Jacobian values `values` of the original rows.
  Eigen::VectorXd transposed_product(const Eigen::VectorXd& values, const Eigen::VectorXd& v) const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(size_);
    for (std::size_t k = 0; k < jacobian_.size(); ++k) {
      out[jacobian_[k].second] += values[static_cast<Eigen::Index>(k)] * v[jacobian_[k].first];
    }
    for (int r = 0; r < m_; ++r) {
      if (slack(r) >= 0) out[slack(r)] -= v[r];
    }
    return out;
  }
  double barrier_objective(const Eigen::VectorXd& y, double mu) const {
    double f = nlp_.objective(y.head(n_));
    for (int i = 0; i < size_; ++i) {
      if (has_lower(i)) f -= mu * std::log(y[i] - lower_[i]);
      if (has_upper(i)) f -= mu * std::log(upper_[i] - y[i]);
    }
    return f;
  }
  // The start: the NLP's initial point and its rows' values, pushed inside their bounds (as Ipopt does).
  Eigen::VectorXd start() const {
    Eigen::VectorXd y(size_);
    y.head(n_) = nlp_.initial_point();
    const Eigen::VectorXd g = nlp_.constraints(y.head(n_));
    for (int r = 0; r < m_; ++r) {
      if (slack(r) >= 0) y[slack(r)] = g[r];
    }
    for (int i = 0; i < size_; ++i) {
      const double l = lower_[i], u = upper_[i];
      if (fixed(i)) {
        y[i] = l;
      } else if (std::isfinite(l) && std::isfinite(u)) {
        const double push_l = std::min(kBoundPush * std::max(1.0, std::abs(l)), kBoundPush * (u - l));
        const double push_u = std::min(kBoundPush * std::max(1.0, std::abs(u)), kBoundPush * (u - l));
        y[i] = std::clamp(y[i], l + push_l, u - push_u);
      } else if (std::isfinite(l)) {
        y[i] = std::max(y[i], l + kBoundPush * std::max(1.0, std::abs(l)));
      } else if (std::isfinite(u)) {
        y[i] = std::min(y[i], u - kBoundPush * std::max(1.0, std::abs(u)));
      }
    }
    return y;
  }

 private:
  const Nlp& nlp_;
  int n_, m_, size_ = 0;
  Eigen::VectorXd row_lo_, row_hi_, lower_, upper_;
  std::vector<int> slack_;
  std::vector<std::pair<int, int>> jacobian_, hessian_;
};

// The KKT matrix's pattern, built once; each iteration writes its values in place.
class KktMatrix {
 public:
  explicit KktMatrix(const SlackForm& form) : form_(form) {
    const int N = form.size(), m = form.rows();
    std::vector<Eigen::Triplet<double>> pattern;
    for (const auto& [r, c] : form.hessian()) pattern.emplace_back(r, c, 0.0);
    for (const auto& [r, c] : form.jacobian()) pattern.emplace_back(N + r, c, 0.0);
    for (int r = 0; r < m; ++r) {
      if (form.slack(r) >= 0) pattern.emplace_back(N + r, form.slack(r), 0.0);
    }
    for (int i = 0; i < N + m; ++i) pattern.emplace_back(i, i, 0.0);
    matrix_.resize(N + m, N + m);
    matrix_.setFromTriplets(pattern.begin(), pattern.end());
    matrix_.makeCompressed();
    const auto slot = [this](int r, int c) {
      const int* begin = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[c];
      const int* end = matrix_.innerIndexPtr() + matrix_.outerIndexPtr()[c + 1];
      return static_cast<int>(std::lower_bound(begin, end, r) - matrix_.innerIndexPtr());
    };
    for (const auto& [r, c] : form.hessian()) hessian_slot_.push_back(slot(r, c));
    for (const auto& [r, c] : form.jacobian()) jacobian_slot_.push_back(slot(N + r, c));
    for (int r = 0; r < m; ++r) {
      if (form.slack(r) >= 0) slack_slot_.push_back(slot(N + r, form.slack(r)));
    }
    for (int i = 0; i < N + m; ++i) diagonal_slot_.push_back(slot(i, i));
  }

  // W + Sigma (fixed variables: 1, their rows and columns empty), A, -delta_c I.
  void set(const Eigen::VectorXd& hessian, const Eigen::VectorXd& jacobian, const Eigen::VectorXd& sigma) {
    const int N = form_.size();
    double* v = matrix_.valuePtr();
    std::fill(v, v + matrix_.nonZeros(), 0.0);
    for (std::size_t k = 0; k < hessian_slot_.size(); ++k) {
      const auto& [r, c] = form_.hessian()[k];
      if (!form_.fixed(r) && !form_.fixed(c)) v[hessian_slot_[k]] += hessian[static_cast<Eigen::Index>(k)];
    }
    for (std::size_t k = 0; k < jacobian_slot_.size(); ++k) {
      if (!form_.fixed(form_.jacobian()[k].second)) v[jacobian_slot_[k]] += jacobian[static_cast<Eigen::Index>(k)];
    }
    for (const int s : slack_slot_) v[s] = -1.0;
    for (int i = 0; i < N; ++i) v[diagonal_slot_[static_cast<std::size_t>(i)]] += form_.fixed(i) ? 1.0 : sigma[i];
    for (std::size_t i = static_cast<std::size_t>(N); i < diagonal_slot_.size(); ++i) {
      v[diagonal_slot_[i]] = -kConstraintRegularisation;
    }
    primal_diagonal_.resize(N);
    for (int i = 0; i < N; ++i) primal_diagonal_[i] = v[diagonal_slot_[static_cast<std::size_t>(i)]];
  }
  // W + Sigma + delta_w I on the free variables.
  void regularise(double delta_w) {
    double* v = matrix_.valuePtr();
    for (int i = 0; i < form_.size(); ++i) {
      v[diagonal_slot_[static_cast<std::size_t>(i)]] = primal_diagonal_[i] + (form_.fixed(i) ? 0.0 : delta_w);
    }
  }
  const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }

 private:
  const SlackForm& form_;
  Eigen::SparseMatrix<double> matrix_;  // lower triangle
  std::vector<int> hessian_slot_, jacobian_slot_, slack_slot_, diagonal_slot_;
  Eigen::VectorXd primal_diagonal_;
};

using Ldlt = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>>;

// Factors the KKT matrix with Ipopt's inertia correction: delta_w from 0, then from a third of the last iteration's
// (1e-4 where that needed none), raised by 8 (by 100 from 1e-4), until D has exactly as many negative entries as
// there are constraints. Returns the delta_w that gave that inertia, none where no attempt did.
std::optional<double> factor_with_inertia(KktMatrix& kkt, Ldlt& ldlt, int constraints, double last_delta_w) {
  double delta_w = 0.0;
  for (int attempt = 0; attempt < 60 && delta_w < 1e40; ++attempt) {
    kkt.regularise(delta_w);
    ldlt.factorize(kkt.matrix());
    if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() < 0.0).count() == constraints) return delta_w;
    if (delta_w == 0.0) {
      delta_w = last_delta_w == 0.0 ? 1e-4 : std::max(1e-20, last_delta_w / 3.0);
    } else {
      delta_w *= last_delta_w == 0.0 ? 100.0 : 8.0;
    }
  }
  return std::nullopt;
}

// Ipopt's filter line search on (theta, phi) = (||c||_1, the barrier objective): a trial point is acceptable to the
// filter and either lowers phi by the Armijo rule (where the step is a descent for phi that dominates the
// infeasibility, the switching condition) or lowers theta or phi enough; theta may never exceed 1e4 times the
// start's (at least 1e4).
class FilterLineSearch {
 public:
  explicit FilterLineSearch(double start_theta)
      : theta_max_(1e4 * std::max(1.0, start_theta)), theta_min_(1e-4 * std::max(1.0, start_theta)) {}

  // A new barrier parameter makes a new problem: the filter starts again.
  void clear() { filter_.clear(); }

  // The largest step primal_max / 2^k (down to kSmallestStep) along dy from y whose trial point is acceptable, at
  // the iterate's theta, phi and phi's slope along dy; where the filter blocks every one, the search is repeated
  // without it; none where nothing is acceptable.
  std::optional<double> search(const SlackForm& form, const Eigen::VectorXd& y, const Eigen::VectorXd& dy, double mu,
                               double primal_max, double theta, double phi, double slope) {
    std::optional<double> alpha = pass(form, y, dy, mu, primal_max, theta, phi, slope);
    if (!alpha && !filter_.empty()) {
      filter_.clear();
      alpha = pass(form, y, dy, mu, primal_max, theta, phi, slope);
    }
    return alpha;
  }

 private:
  std::optional<double> pass(const SlackForm& form, const Eigen::VectorXd& y, const Eigen::VectorXd& dy, double mu,
                             double primal_max, double theta, double phi, double slope) {
    for (double alpha = primal_max; alpha >= kSmallestStep; alpha /= 2.0) {
      const Eigen::VectorXd trial = y + alpha * dy;
      const double theta_trial = form.constraints(trial).lpNorm<1>();
      const double phi_trial = form.barrier_objective(trial, mu);
      if (!std::isfinite(phi_trial) || !(theta_trial <= theta_max_)) continue;
      const bool in_filter = std::any_of(filter_.begin(), filter_.end(), [&](const std::pair<double, double>& f) {
        return theta_trial >= f.first && phi_trial >= f.second;
      });
      if (in_filter) continue;
      const bool switching = slope < 0.0 && alpha * std::pow(-slope, 2.3) > std::pow(theta, 1.1);
      const bool armijo = phi_trial <= phi + kArmijo * alpha * slope;
      if (switching && theta <= theta_min_) {
        if (armijo) return alpha;
      } else if (theta_trial <= (1.0 - kFilterMargin) * theta || phi_trial <= phi - kFilterObjectiveMargin * theta) {
        if (!(switching && armijo)) {
          filter_.emplace_back((1.0 - kFilterMargin) * theta, phi - kFilterObjectiveMargin * theta);
        }
        return alpha;
      }
    }
    return std::nullopt;
  }

  double theta_max_, theta_min_;
  std::vector<std::pair<double, double>> filter_;  // (theta, phi) pairs a trial point must improve on
};

}  // namespace

NlpResult solve_with_interior_point(const Nlp& nlp, const NlpOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const SlackForm form(nlp);
  const int N = form.size(), m = form.rows(), n = form.variables();
  const Eigen::VectorXd &l = form.lower(), &u = form.upper();
  KktMatrix kkt(form);
  Ldlt ldlt;
  ldlt.analyzePattern(kkt.matrix());

  Eigen::VectorXd y = form.start(), lambda = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd z_lower = Eigen::VectorXd::Zero(N), z_upper = Eigen::VectorXd::Zero(N);
  for (int i = 0; i < N; ++i) {
    if (form.has_lower(i)) z_lower[i] = 1.0;
    if (form.has_upper(i)) z_upper[i] = 1.0;
  }
  double mu = kInitialBarrier, last_delta_w = 0.0;
  int failed_searches = 0;
  FilterLineSearch line_search(form.constraints(y).lpNorm<1>());
  NlpResult result;
  result.status = "Maximum_Iterations_Exceeded";
  result.termination = Termination::kNoConvergence;

  for (int iteration = 0;; ++iteration) {
    const Eigen::VectorXd x = y.head(n);
    const Eigen::VectorXd c = form.constraints(y);
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(N);
    gradient.head(n) = nlp.objective_gradient(x);
    const Eigen::VectorXd jacobian = nlp.jacobian_values(x);
    const Eigen::VectorXd multiplied = form.transposed_product(jacobian, lambda);
    Eigen::VectorXd dual = gradient + multiplied - z_lower + z_upper;
    for (int i = 0; i < N; ++i) {
      if (form.fixed(i)) dual[i] = 0.0;
    }
    const auto complementarity = [&](double target) {
      double e = 0.0;
      for (int i = 0; i < N; ++i) {
        if (form.has_lower(i)) e = std::max(e, std::abs((y[i] - l[i]) * z_lower[i] - target));
        if (form.has_upper(i)) e = std::max(e, std::abs((u[i] - y[i]) * z_upper[i] - target));
      }
      return e;
    };
    // Ipopt's scaling of the dual and complementarity errors by the multipliers' size (s_max = 100).
    const double scale = std::max(100.0, (lambda.lpNorm<1>() + z_lower.lpNorm<1>() + z_upper.lpNorm<1>()) /
                                             std::max(1, m + 2 * N)) / 100.0;
    const auto error = [&](double target) {
      return std::max({dual.lpNorm<Eigen::Infinity>() / scale, c.lpNorm<Eigen::Infinity>(),
                       complementarity(target) / scale});
    };
    result.iterations = iteration;
    if (error(0.0) <= options.tolerance && c.lpNorm<Eigen::Infinity>() <= options.constraint_tolerance) {
      result.status = "Solve_Succeeded";
      result.termination = Termination::kSuccess;
      break;
    }
    if (iteration >= options.max_iterations) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() > options.max_seconds) {
      result.status = "Maximum_Time_Exceeded";
      break;
    }
    const double mu_before = mu;
    while (mu > options.tolerance / 10.0 && error(mu) <= 10.0 * mu) {
      mu = std::max(options.tolerance / 10.0, std::min(0.2 * mu, std::pow(mu, 1.5)));
    }
    const double theta = c.lpNorm<1>();
    if (mu != mu_before) line_search.clear();

    Eigen::VectorXd sigma = Eigen::VectorXd::Zero(N), barrier_gradient = gradient;
    for (int i = 0; i < N; ++i) {
      if (form.has_lower(i)) {
        sigma[i] += z_lower[i] / (y[i] - l[i]);
        barrier_gradient[i] -= mu / (y[i] - l[i]);
      }
      if (form.has_upper(i)) {
        sigma[i] += z_upper[i] / (u[i] - y[i]);
        barrier_gradient[i] += mu / (u[i] - y[i]);
      }
    }
    kkt.set(nlp.hessian_values(x, 1.0, lambda), jacobian, sigma);
    Eigen::VectorXd rhs(N + m);
    rhs.head(N) = -(barrier_gradient + multiplied);
    for (int i = 0; i < N; ++i) {
      if (form.fixed(i)) rhs[i] = 0.0;
    }
    rhs.tail(m) = -c;
    const std::optional<double> delta_w = factor_with_inertia(kkt, ldlt, m, last_delta_w);
    if (!delta_w) {
      result.status = "Factorisation_Failed";
      result.termination = Termination::kFailure;
      break;
    }
    last_delta_w = *delta_w;
    const Eigen::VectorXd step = ldlt.solve(rhs);
    const Eigen::VectorXd dy = step.head(N), dlambda = step.tail(m);
    Eigen::VectorXd dz_lower = Eigen::VectorXd::Zero(N), dz_upper = Eigen::VectorXd::Zero(N);
    const double tau = std::max(0.99, 1.0 - mu);
    double primal_max = 1.0, dual_step = 1.0;
    for (int i = 0; i < N; ++i) {
      if (form.has_lower(i)) {
        dz_lower[i] = mu / (y[i] - l[i]) - z_lower[i] - z_lower[i] / (y[i] - l[i]) * dy[i];
        if (dy[i] < 0.0) primal_max = std::min(primal_max, -tau * (y[i] - l[i]) / dy[i]);
        if (dz_lower[i] < 0.0) dual_step = std::min(dual_step, -tau * z_lower[i] / dz_lower[i]);
      }
      if (form.has_upper(i)) {
        dz_upper[i] = mu / (u[i] - y[i]) - z_upper[i] + z_upper[i] / (u[i] - y[i]) * dy[i];
        if (dy[i] > 0.0) primal_max = std::min(primal_max, tau * (u[i] - y[i]) / dy[i]);
        if (dz_upper[i] < 0.0) dual_step = std::min(dual_step, -tau * z_upper[i] / dz_upper[i]);
      }
    }
    const std::optional<double> alpha = line_search.search(form, y, dy, mu, primal_max, theta,
                                                           form.barrier_objective(y, mu), barrier_gradient.dot(dy));
    // No acceptable trial point: the primal iterate stays and only the bound multipliers move, which changes Sigma
    // and so the next direction (where Ipopt would enter its restoration phase). Measured on the 20-step grids of the
    // tests' 40 random problems: every one then converges, 11 of them through such steps.
    if (alpha) {
      failed_searches = 0;
      y += *alpha * dy;
      lambda += dual_step * dlambda;
    } else if (++failed_searches > kMaxFailedSearches) {
      result.status = "Line_Search_Failed";
      break;
    }
    z_lower += dual_step * dz_lower;
    z_upper += dual_step * dz_upper;
    for (int i = 0; i < N; ++i) {
      if (form.has_lower(i)) {
        const double d = y[i] - l[i];
        z_lower[i] = std::clamp(z_lower[i], mu / (kMultiplierSafeguard * d), kMultiplierSafeguard * mu / d);
      }
      if (form.has_upper(i)) {
        const double d = u[i] - y[i];
        z_upper[i] = std::clamp(z_upper[i], mu / (kMultiplierSafeguard * d), kMultiplierSafeguard * mu / d);
      }
    }
    if (options.on_iteration) {
      options.on_iteration(iteration + 1, nlp.objective(y.head(n)), form.constraints(y).lpNorm<Eigen::Infinity>());
    }
  }
  result.x = y.head(n);
  result.objective = nlp.objective(result.x);
  result.max_violation = max_violation(nlp, result.x);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace trajan::optimise
