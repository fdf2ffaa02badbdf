// trajan's interior point (interior_point.cc): known optima of small NLPs (bounds, equality and inequality rows,
// fixed variables, a nonconvex one that needs the inertia correction), failure reported with its status, and the
// grid transcription's optimum as Ipopt finds it.

#include <catch2/catch.hpp>
#include <limits>
#include <utility>
#include <vector>

#include "support/random_problems.h"
#include "trajan/optimise/grid_bound.h"
#include "trajan/optimise/min_time.h"
#include "trajan/optimise/nlp.h"
#include "trajan/optimise/optimiser.h"

namespace trajan::optimise {
namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

constexpr double kInf = std::numeric_limits<double>::infinity();

// A small NLP given by its parts: f, g and their derivatives, dense (a test needs no more).
struct SmallNlp final : Nlp {
  int n = 0, m = 0;
  Eigen::VectorXd x_lo, x_hi, g_lo, g_hi, start;
  std::function<double(const Eigen::VectorXd&)> f;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> grad_f, g;
  std::function<Eigen::MatrixXd(const Eigen::VectorXd&)> jac_g;
  // sigma * hess f + sum lambda_r hess g_r
  std::function<Eigen::MatrixXd(const Eigen::VectorXd&, double, const Eigen::VectorXd&)> hess;

  int num_variables() const override { return n; }
  int num_constraints() const override { return m; }
  void variable_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override { lo = x_lo, hi = x_hi; }
  void constraint_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override { lo = g_lo, hi = g_hi; }
  Eigen::VectorXd initial_point() const override { return start; }
  double objective(const Eigen::VectorXd& x) const override { return f(x); }
  Eigen::VectorXd objective_gradient(const Eigen::VectorXd& x) const override { return grad_f(x); }
  Eigen::VectorXd constraints(const Eigen::VectorXd& x) const override { return g(x); }
  std::vector<std::pair<int, int>> jacobian_structure() const override {
    std::vector<std::pair<int, int>> s;
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < n; ++c) s.emplace_back(r, c);
    return s;
  }
  Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const override {
    const Eigen::MatrixXd J = jac_g(x);
    Eigen::VectorXd v(m * n);
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < n; ++c) v[r * n + c] = J(r, c);
    return v;
  }
  std::vector<std::pair<int, int>> hessian_structure() const override {
    std::vector<std::pair<int, int>> s;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c <= r; ++c) s.emplace_back(r, c);
    return s;
  }
  Eigen::VectorXd hessian_values(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda) const override {
    const Eigen::MatrixXd H = hess(x, sigma, lambda);
    std::vector<double> v;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c <= r; ++c) v.push_back(H(r, c));
    return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
};

NlpOptions tight() {
  NlpOptions o;
  o.backend = "interior-point";
  o.tolerance = 1e-9;
  return o;
}

// min (x0 - 1)^2 + (x1 - 2)^2 + (x2 - 1)^2, x0 + x1 = 2, x1 <= 1.2 as a row, 0 <= x0 <= 10, x2 fixed at 3:
// on the line the unconstrained optimum is (0.5, 1.5), cut by the row to (0.8, 1.2).
SmallNlp quadratic(double rhs) {
  SmallNlp p;
  p.n = 3, p.m = 2;
  p.x_lo = Eigen::Vector3d(0.0, -kInf, 3.0), p.x_hi = Eigen::Vector3d(10.0, kInf, 3.0);
  p.g_lo = Eigen::Vector2d(rhs, -1.0), p.g_hi = Eigen::Vector2d(rhs, 1.2);
  p.start = Eigen::Vector3d(5.0, -3.0, 3.0);
  p.f = [](const Eigen::VectorXd& x) { return (x - Eigen::Vector3d(1, 2, 1)).squaredNorm(); };
  p.grad_f = [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return 2.0 * (x - Eigen::Vector3d(1, 2, 1)); };
  p.g = [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return Eigen::Vector2d(x[0] + x[1], x[1]); };
  p.jac_g = [](const Eigen::VectorXd&) -> Eigen::MatrixXd {
    Eigen::MatrixXd J(2, 3);
    J << 1, 1, 0, 0, 1, 0;
    return J;
  };
  p.hess = [](const Eigen::VectorXd&, double sigma, const Eigen::VectorXd&) -> Eigen::MatrixXd {
    return 2.0 * sigma * Eigen::Matrix3d::Identity();
  };
  return p;
}

TEST_CASE("interior point: a bounded quadratic with an equality, an active inequality row and a fixed variable",
          "[optimise][interior_point]") {
  const NlpResult r = solve_with_interior_point(quadratic(2.0), tight());
  INFO(r.status << " after " << r.iterations << " iterations");
  REQUIRE(r.termination == Termination::kSuccess);
  CHECK(r.status == "Solve_Succeeded");
  CHECK_THAT(r.x[0], WithinAbs(0.8, 1e-7));
  CHECK_THAT(r.x[1], WithinAbs(1.2, 1e-7));
  CHECK(r.x[2] == 3.0);
  CHECK_THAT(r.objective, WithinAbs(0.04 + 0.64 + 4.0, 1e-7));
  CHECK(r.max_violation <= 1e-9);
}

TEST_CASE("interior point: a nonconvex problem through the inertia correction", "[optimise][interior_point]") {
  // min x0 x1 on the circle x0^2 + x1^2 = 2: minima (1, -1) and (-1, 1), value -1. At the start the Hessian of the
  // Lagrangian [[2 lambda, 1], [1, 2 lambda]] is indefinite (lambda = 0).
  SmallNlp p;
  p.n = 2, p.m = 1;
  p.x_lo = Eigen::Vector2d(-5, -5), p.x_hi = Eigen::Vector2d(5, 5);
  p.g_lo = p.g_hi = Eigen::VectorXd::Constant(1, 2.0);
  p.start = Eigen::Vector2d(1.2, -0.3);
  p.f = [](const Eigen::VectorXd& x) { return x[0] * x[1]; };
  p.grad_f = [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return Eigen::Vector2d(x[1], x[0]); };
  p.g = [](const Eigen::VectorXd& x) -> Eigen::VectorXd { return Eigen::VectorXd::Constant(1, x.squaredNorm()); };
  p.jac_g = [](const Eigen::VectorXd& x) -> Eigen::MatrixXd { return 2.0 * x.transpose(); };
  p.hess = [](const Eigen::VectorXd&, double sigma, const Eigen::VectorXd& lambda) -> Eigen::MatrixXd {
    Eigen::Matrix2d H;
    H << 2 * lambda[0], sigma, sigma, 2 * lambda[0];
    return H;
  };
  const NlpResult r = solve_with_interior_point(p, tight());
  INFO(r.status << " after " << r.iterations << " iterations, x = " << r.x.transpose());
  REQUIRE(r.termination == Termination::kSuccess);
  CHECK_THAT(r.objective, WithinAbs(-1.0, 1e-7));
  CHECK_THAT(r.x[0], WithinAbs(1.0, 1e-6));
  CHECK_THAT(r.x[1], WithinAbs(-1.0, 1e-6));
}

TEST_CASE("interior point: an infeasible problem and an iteration limit end without success, the status named",
          "[optimise][interior_point]") {
  // x0 + x1 = 25 with 0 <= x0 <= 10: no point.
  NlpOptions o = tight();
  o.max_iterations = 200;
  const NlpResult infeasible = solve_with_interior_point(quadratic(25.0), o);
  INFO(infeasible.status);
  CHECK(infeasible.termination != Termination::kSuccess);
  CHECK(infeasible.status != "Solve_Succeeded");
  CHECK(infeasible.max_violation > 1e-3);
  o.max_iterations = 2;
  const NlpResult stopped = solve_with_interior_point(quadratic(2.0), o);
  CHECK(stopped.termination == Termination::kNoConvergence);
  CHECK(stopped.status == "Maximum_Iterations_Exceeded");
  CHECK(stopped.iterations == 2);
}

TEST_CASE("interior point: the grid transcription's optimum as Ipopt finds it, within its limits",
          "[optimise][interior_point][grid_bound]") {
  // The optimiser's seed grid (20 steps, to 1e-6) on random problems of 2-6 joints and 1-5 via points, from the
  // stopping seed. Both are local solvers of a nonconvex NLP, so both optima are compared to 1e-3 relative (measured
  // on these: within 3e-4; on 40 such problems trajan's was the lower on 15, took 0.6 s against Ipopt's 5.4 s).
  for (int c = 0; c < 6; ++c) {
    const Problem p = test::random_via_problem(2 + c % 5, 1 + c % 5, 700 + static_cast<unsigned>(c));
    const PiecewisePolynomial start = jerk_limited_trajectory(p, stopping_states(p));
    NlpOptions o = solver_options("ipopt");
    o.tolerance = 1e-6;
    const GridBound ipopt = grid_bound(p, 20, o, start);
    o.backend = "interior-point";
    const GridBound own = grid_bound(p, 20, o, start);
    INFO("problem " << c << ": " << test::describe(p) << "; Ipopt " << ipopt.duration << " s (" << ipopt.solver.status
                    << "), interior point " << own.duration << " s (" << own.solver.status << ", "
                    << own.solver.iterations << " iterations) " << own.infeasibility);
    REQUIRE(ipopt.solver.termination == Termination::kSuccess);
    REQUIRE(own.solver.termination == Termination::kSuccess);
    CHECK(own.feasible);
    CHECK_THAT(own.duration, WithinRel(ipopt.duration, 1e-3));
  }
}

}  // namespace
}  // namespace trajan::optimise
