#pragma once

// A smooth nonlinear program, as the transcriptions state it and the backends (Ipopt, NLopt) solve it:
//
//   minimise f(x)  subject to  x_lo <= x <= x_hi,  g_lo <= g(x) <= g_hi
//
// with exact first derivatives: the gradient of f, and the Jacobian of g in a fixed sparse structure. Equality
// constraints have g_lo = g_hi; a missing bound is +-infinity.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "trajan/core/termination.h"

namespace trajan::optimise {

class Nlp {
 public:
  virtual ~Nlp() = default;
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  virtual void constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  virtual Eigen::VectorXd initial_point() const = 0;
  virtual double objective(const Eigen::VectorXd& x) const = 0;
  virtual Eigen::VectorXd objective_gradient(const Eigen::VectorXd& x) const = 0;
  virtual Eigen::VectorXd constraints(const Eigen::VectorXd& x) const = 0;
  // The (row, column) of every structural nonzero of dg/dx, and their values in the same order.
  virtual std::vector<std::pair<int, int>> jacobian_structure() const = 0;
  virtual Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const = 0;
  // The Hessian of the Lagrangian sigma f + sum_r lambda_r g_r, lower triangle (row >= column), when the
  // transcription has it exactly; an empty structure makes Ipopt use L-BFGS instead.
  virtual std::vector<std::pair<int, int>> hessian_structure() const { return {}; }
  virtual Eigen::VectorXd hessian_values(const Eigen::VectorXd& x, double sigma,
                                         const Eigen::VectorXd& lambda) const {
    (void)x, (void)sigma, (void)lambda;
    return {};
  }
};

// Per-iteration report: iteration, objective, max constraint violation. The CLI prints it on stderr.
using IterationCallback = std::function<void(int iteration, double objective, double violation)>;

struct NlpOptions {
  std::string backend = "ipopt";        // ipopt | nlopt | interior-point (grid_bound.h's grids only)
  std::string nlopt_algorithm = "slsqp";  // slsqp | mma | ccsaq (NLopt's gradient-based local solvers)
  int max_iterations = 3000;
  double max_seconds = 60.0;  // wall-clock bound [s]
  double tolerance = 1e-10;   // relative objective tolerance (Ipopt: tol; NLopt: ftol_rel)
  double constraint_tolerance = 1e-9;
  // Ipopt's adaptive barrier update (mu_strategy adaptive) instead of the monotone one: the grid bound's NLP
  // (grid_bound.h) needs about 40 % fewer iterations with it.
  bool adaptive_barrier = false;
  // MUMPS's diagonal scaling and AMF ordering instead of its automatic choice (Ipopt's mumps_scaling 77,
  // mumps_pivot_order 7), for large sparse transcriptions (the grid NLPs of grid_bound.h, path-min-time's jerk
  // stage). On the grids the automatic scaling, recomputed at every factorisation, was a third of each iteration
  // (the benchmark's 10-via seed grid: 27 -> 17 ms); the min-time and quintic NLPs gained nothing. The ordering is
  // named because without that scaling the automatic choice can fall on SCOTCH, whose random seed made results
  // differ from run to run.
  bool diagonal_scaling = false;
  IterationCallback on_iteration;  // may be empty
};

struct NlpResult {
  Eigen::VectorXd x;
  Termination termination = Termination::kFailure;
  std::string status;  // the backend's own name for how it ended, e.g. "Solve_Succeeded", "NLOPT_XTOL_REACHED"
  int iterations = 0;  // Ipopt iterations; NLopt objective evaluations
  double seconds = 0.0;
  double objective = 0.0;
  double max_violation = 0.0;  // max over bounds and constraints of the distance outside them
};

// Solves with the backend named in options.backend; throws InvalidInput for an unknown backend or algorithm.
NlpResult solve(const Nlp& nlp, const NlpOptions& options);
NlpResult solve_with_ipopt(const Nlp& nlp, const NlpOptions& options);
NlpResult solve_with_nlopt(const Nlp& nlp, const NlpOptions& options);
// trajan's own primal-dual interior point on Eigen's sparse LDL^T (interior_point.cc), for NLPs with an exact
// Hessian whose KKT matrices are banded (the grid transcriptions, grid_bound.h): backend "interior-point". It honours
// tolerance, constraint_tolerance, max_iterations, max_seconds and on_iteration; the MUMPS options are Ipopt's.
NlpResult solve_with_interior_point(const Nlp& nlp, const NlpOptions& options);

// max over variable bounds and constraints of how far x lies outside them.
double max_violation(const Nlp& nlp, const Eigen::VectorXd& x);

}  // namespace trajan::optimise
