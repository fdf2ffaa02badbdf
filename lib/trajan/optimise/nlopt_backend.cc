// NLopt's gradient-based local solvers (SLSQP by default) behind the Nlp interface, through NLopt's C API (its C++
// wrapper reports the end by exceptions, which would lose the status name). Two-sided constraints become one or two
// one-sided ones, equalities stay equalities; the Jacobian is handed over dense, as NLopt wants it.

#include <nlopt.h>

#include <Eigen/Cholesky>

#include <chrono>
#include <cmath>
#include <memory>

#include "trajan/core/error.h"
#include "trajan/core/interruption.h"
#include "trajan/optimise/nlp.h"

namespace trajan::optimise {
namespace {

struct Side {
  int row;
  double bound;
  double sign;  // +1: g - bound <= 0; -1: bound - g <= 0; equality rows use +1 with g - bound = 0
};

struct Context {
  const Nlp& nlp;
  const NlpOptions& options;
  std::vector<std::pair<int, int>> structure;
  std::vector<Side> inequalities, equalities;
  int evaluations = 0;
  Eigen::VectorXd last;  // the last point SLSQP evaluated
  nlopt_opt opt = nullptr;
};

Eigen::VectorXd to_vector(unsigned n, const double* x) {
  return Eigen::Map<const Eigen::VectorXd>(x, static_cast<Eigen::Index>(n));
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  const Eigen::VectorXd xv = to_vector(n, x);
  const double f = c->nlp.objective(xv);
  c->last = xv;
  if (grad != nullptr) {
    const Eigen::VectorXd g = c->nlp.objective_gradient(xv);
    for (unsigned i = 0; i < n; ++i) grad[i] = g[i];
  }
  ++c->evaluations;
  if (c->options.on_iteration) c->options.on_iteration(c->evaluations, f, max_violation(c->nlp, xv));
  if (stop_requested()) nlopt_force_stop(c->opt);  // NLopt returns NLOPT_FORCED_STOP
  return f;
}

void constraints(const std::vector<Side>& sides, const Context& c, unsigned n, const double* x, double* result,
                 double* grad) {
  const Eigen::VectorXd xv = to_vector(n, x);
  const Eigen::VectorXd g = c.nlp.constraints(xv);
  for (std::size_t k = 0; k < sides.size(); ++k) result[k] = sides[k].sign * (g[sides[k].row] - sides[k].bound);
  if (grad == nullptr) return;
  // Dense rows of the Jacobian, scattered from the sparse structure.
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(c.nlp.num_constraints(), n);
  const Eigen::VectorXd values = c.nlp.jacobian_values(xv);
  for (std::size_t k = 0; k < c.structure.size(); ++k) {
    jacobian(c.structure[k].first, c.structure[k].second) += values[static_cast<Eigen::Index>(k)];
  }
  for (std::size_t k = 0; k < sides.size(); ++k) {
    for (unsigned i = 0; i < n; ++i) grad[k * n + i] = sides[k].sign * jacobian(sides[k].row, i);
  }
}

void inequality_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const auto* c = static_cast<const Context*>(data);
  (void)m;
  constraints(c->inequalities, *c, n, x, result, grad);
}

void equality_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const auto* c = static_cast<const Context*>(data);
  (void)m;
  constraints(c->equalities, *c, n, x, result, grad);
}

nlopt_algorithm algorithm_named(const std::string& name) {
  if (name == "slsqp") return NLOPT_LD_SLSQP;
  if (name == "mma") return NLOPT_LD_MMA;
  if (name == "ccsaq") return NLOPT_LD_CCSAQ;
  throw InvalidInput("NLopt algorithm '" + name + "' is not one of slsqp, mma, ccsaq");
}

Termination termination_of(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED: return Termination::kSuccess;
    case NLOPT_MAXEVAL_REACHED:
    case NLOPT_MAXTIME_REACHED:
    case NLOPT_ROUNDOFF_LIMITED: return Termination::kNoConvergence;
    default: return Termination::kFailure;
  }
}

// Newton projection of x onto the constraints (minimum-norm steps in the variables not at a bound): SLSQP's last
// iterates approach feasibility only linearly, and NLopt then hands back the best point within the tolerance,
// which may be the seed. Returns false when it does not reach the tolerance in a few steps.
bool restore_feasibility(const Nlp& nlp, Eigen::VectorXd& x, double tolerance) {
  Eigen::VectorXd lo, hi, glo, ghi;
  nlp.variable_bounds(lo, hi);
  nlp.constraint_bounds(glo, ghi);
  const std::vector<std::pair<int, int>> structure = nlp.jacobian_structure();
  for (int step = 0; step < 10; ++step) {
    const Eigen::VectorXd g = nlp.constraints(x);
    const Eigen::VectorXd residual = g - g.cwiseMax(glo).cwiseMin(ghi);
    if (residual.cwiseAbs().maxCoeff() <= tolerance) return true;
    std::vector<int> rows;
    for (int r = 0; r < g.size(); ++r) {
      if (glo[r] == ghi[r] || residual[r] != 0.0) rows.push_back(r);
    }
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), x.size());
    std::vector<int> row_of(static_cast<std::size_t>(g.size()), -1);
    for (std::size_t k = 0; k < rows.size(); ++k) row_of[static_cast<std::size_t>(rows[k])] = static_cast<int>(k);
    const Eigen::VectorXd values = nlp.jacobian_values(x);
    for (std::size_t k = 0; k < structure.size(); ++k) {
      const int r = row_of[static_cast<std::size_t>(structure[k].first)], c = structure[k].second;
      const bool free = x[c] > lo[c] + 1e-12 && x[c] < hi[c] - 1e-12;
      if (r >= 0 && free) J(r, c) += values[static_cast<Eigen::Index>(k)];
    }
    Eigen::VectorXd r(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t k = 0; k < rows.size(); ++k) r[static_cast<Eigen::Index>(k)] = residual[rows[k]];
    const Eigen::MatrixXd normal = J * J.transpose() + 1e-14 * Eigen::MatrixXd::Identity(r.size(), r.size());
    x = (x - J.transpose() * normal.ldlt().solve(r)).cwiseMax(lo).cwiseMin(hi);
  }
  return max_violation(nlp, x) <= tolerance;
}

}  // namespace

NlpResult solve_with_nlopt(const Nlp& nlp, const NlpOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const nlopt_algorithm algorithm = algorithm_named(options.nlopt_algorithm);
  const int n = nlp.num_variables();
  Context context{nlp, options, nlp.jacobian_structure(), {}, {}, 0, {}, nullptr};
  Eigen::VectorXd lo, hi, glo, ghi;
  nlp.variable_bounds(lo, hi);
  nlp.constraint_bounds(glo, ghi);
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    if (glo[r] == ghi[r]) {
      context.equalities.push_back({r, glo[r], 1.0});
      continue;
    }
    if (std::isfinite(ghi[r])) context.inequalities.push_back({r, ghi[r], 1.0});
    if (std::isfinite(glo[r])) context.inequalities.push_back({r, glo[r], -1.0});
  }
  std::unique_ptr<nlopt_opt_s, decltype(&nlopt_destroy)> opt(nlopt_create(algorithm, static_cast<unsigned>(n)),
                                                             &nlopt_destroy);
  context.opt = opt.get();
  nlopt_set_lower_bounds(opt.get(), lo.data());
  nlopt_set_upper_bounds(opt.get(), hi.data());
  nlopt_set_min_objective(opt.get(), objective, &context);
  if (!context.inequalities.empty()) {
    const std::vector<double> tol(context.inequalities.size(), options.constraint_tolerance);
    nlopt_add_inequality_mconstraint(opt.get(), static_cast<unsigned>(tol.size()), inequality_constraints, &context,
                                     tol.data());
  }
  if (!context.equalities.empty()) {
    const std::vector<double> tol(context.equalities.size(), options.constraint_tolerance);
    nlopt_add_equality_mconstraint(opt.get(), static_cast<unsigned>(tol.size()), equality_constraints, &context,
                                   tol.data());
  }
  nlopt_set_ftol_rel(opt.get(), options.tolerance);
  nlopt_set_xtol_rel(opt.get(), 1e-14);
  nlopt_set_maxeval(opt.get(), options.max_iterations);
  nlopt_set_maxtime(opt.get(), options.max_seconds);

  Eigen::VectorXd x = nlp.initial_point();
  double f = 0.0;
  const nlopt_result r = nlopt_optimize(opt.get(), x.data(), &f);
  NlpResult result;
  result.status = std::string("NLOPT_") + nlopt_result_to_string(r);
  result.termination = termination_of(r);
  result.iterations = context.evaluations;
  // NLopt returns the best point within the constraint tolerance; when SLSQP's last iterate is better but only
  // nearly feasible, project it and keep it if the projection succeeds (said in the status).
  if (r != NLOPT_FORCED_STOP && context.last.size() == n && nlp.objective(context.last) < f) {
    Eigen::VectorXd polished = context.last;
    if (restore_feasibility(nlp, polished, options.constraint_tolerance) && nlp.objective(polished) < f) {
      x = polished;
      result.status += " (last iterate, projected onto the constraints)";
    }
  }
  result.x = x;
  result.objective = nlp.objective(x);
  result.max_violation = max_violation(nlp, x);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace trajan::optimise
