// The transcriptions' derivatives: Jacobian against central differences of the constraints, Hessian of the
// Lagrangian against central differences of its gradient, at random points near the seed.

#include <catch2/catch.hpp>
#include <random>

#include "trajan/optimise/grid_bound.h"
#include "trajan/optimise/min_time.h"
#include "trajan/optimise/smooth_transcription.h"

namespace trajan::optimise {
namespace {

Problem three_joints_two_vias() {
  Problem p;
  p.limits.velocity = Eigen::Vector3d(2.0, 1.5, 3.0);
  p.limits.acceleration = Eigen::Vector3d(4.0, 3.0, 5.0);
  p.limits.jerk = Eigen::Vector3d(20.0, 15.0, 30.0);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, -1, 0.5), Eigen::Vector3d(-0.5, 1, 2),
                                   Eigen::Vector3d(1, 0.2, -1)}) {
    p.waypoints.push_back({q, std::nullopt, std::nullopt, std::nullopt});
  }
  p.waypoints.front().qd = Eigen::Vector3d(0.3, 0.0, -0.2);
  p.waypoints.front().qdd = Eigen::Vector3d(0.5, 0.0, -0.4);
  return p;
}

Eigen::MatrixXd dense(const std::vector<std::pair<int, int>>& structure, const Eigen::VectorXd& values, int rows,
                      int cols, bool symmetric) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, cols);
  for (std::size_t k = 0; k < structure.size(); ++k) {
    m(structure[k].first, structure[k].second) += values[static_cast<Eigen::Index>(k)];
    if (symmetric && structure[k].first != structure[k].second) {
      m(structure[k].second, structure[k].first) += values[static_cast<Eigen::Index>(k)];
    }
  }
  return m;
}

void check_derivatives(const Nlp& nlp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  Eigen::VectorXd lo, hi;
  nlp.variable_bounds(lo, hi);
  for (int trial = 0; trial < 5; ++trial) {
    // A point inside the bounds near the seed, and random multipliers.
    Eigen::VectorXd x = nlp.initial_point();
    for (int i = 0; i < n; ++i) {
      if (lo[i] == hi[i]) continue;
      x[i] = std::clamp(x[i] + 0.05 * u(rng) + 0.05, lo[i] + 0.01, std::isfinite(hi[i]) ? hi[i] - 1e-3 : x[i] + 1.0);
    }
    const Eigen::VectorXd lambda = Eigen::VectorXd::NullaryExpr(m, [&] { return u(rng); });
    const double sigma = 0.7;
    const Eigen::MatrixXd J = dense(nlp.jacobian_structure(), nlp.jacobian_values(x), m, n, false);
    const Eigen::MatrixXd H = dense(nlp.hessian_structure(), nlp.hessian_values(x, sigma, lambda), n, n, true);
    const auto lagrangian_gradient = [&](const Eigen::VectorXd& y) {
      return Eigen::VectorXd(sigma * nlp.objective_gradient(y) +
                             dense(nlp.jacobian_structure(), nlp.jacobian_values(y), m, n, false).transpose() * lambda);
    };
    const double h = 1e-6;
    for (int c = 0; c < n; ++c) {
      Eigen::VectorXd up = x, down = x;
      up[c] += h;
      down[c] -= h;
      const Eigen::VectorXd dg = (nlp.constraints(up) - nlp.constraints(down)) / (2 * h);
      const Eigen::VectorXd dL = (lagrangian_gradient(up) - lagrangian_gradient(down)) / (2 * h);
      const double df = (nlp.objective(up) - nlp.objective(down)) / (2 * h);
      INFO("trial " << trial << " variable " << c);
      CHECK((J.col(c) - dg).cwiseAbs().maxCoeff() <= 1e-6 * std::max(1.0, dg.cwiseAbs().maxCoeff()));
      CHECK(std::abs(nlp.objective_gradient(x)[c] - df) <= 1e-6 * std::max(1.0, std::abs(df)));
      CHECK((H.col(c) - dL).cwiseAbs().maxCoeff() <= 1e-5 * std::max(1.0, dL.cwiseAbs().maxCoeff()));
    }
  }
}

TEST_CASE("min-time transcription: exact Jacobian and Lagrangian Hessian against central differences",
          "[optimise][derivatives]") {
  Problem p = three_joints_two_vias();
  const std::unique_ptr<Nlp> nlp = min_time_nlp(p, stopping_states(p));
  check_derivatives(*nlp, 1);
  // With task-space rows: the tool speed |J v|^2 at both via points.
  Eigen::MatrixXd J(3, 3);
  J << 0.3, -0.2, 0.1, 0.0, 0.5, -0.4, 0.2, 0.1, 0.6;
  p.optimise.via_speed_limits = {{1, J, 0.4}, {2, 0.5 * J.transpose(), 0.3}};
  p.optimise.min_segment_durations = {0.0, 2.0, 0.0};
  const std::unique_ptr<Nlp> with_tool = min_time_nlp(p, stopping_states(p));
  check_derivatives(*with_tool, 5);
}

TEST_CASE("smooth transcription: exact Jacobian and Lagrangian Hessian against central differences, min-jerk and "
          "time-jerk", "[optimise][derivatives]") {
  const Problem p = three_joints_two_vias();
  const WaypointStates start = stopping_states(p);
  const std::unique_ptr<Nlp> min_jerk = smooth_nlp(p, {6.0, 1.0, 1.0}, uniform_checkpoints(3), start);
  check_derivatives(*min_jerk, 2);
  const std::unique_ptr<Nlp> time_jerk = smooth_nlp(p, {std::nullopt, 1.0, 0.05}, uniform_checkpoints(3), start);
  check_derivatives(*time_jerk, 3);
  // Tracked extrema (velocity, acceleration and jerk of several joints): envelope gradient and Schur-complement
  // Hessian.
  Checkpoints tracked = uniform_checkpoints(3);
  tracked.tracked = {{0, 0, 1, 0.5}, {1, 1, 2, 0.3}, {2, 2, 3, 0.6}, {1, 0, 1, 0.5}};
  const std::unique_ptr<Nlp> with_tracking = smooth_nlp(p, {std::nullopt, 1.0, 0.05}, tracked, start);
  check_derivatives(*with_tracking, 4);
}

TEST_CASE("grid transcription: exact Jacobian and Lagrangian Hessian against central differences, the bound and "
          "time-jerk", "[optimise][derivatives]") {
  const Problem p = three_joints_two_vias();
  const PiecewisePolynomial start = jerk_limited_trajectory(p, stopping_states(p));
  const std::unique_ptr<Nlp> bound = grid_nlp(p, 3, start, {});
  check_derivatives(*bound, 6);
  const std::unique_ptr<Nlp> time_jerk = grid_nlp(p, 3, start, {1.0, 0.05});
  check_derivatives(*time_jerk, 7);
}

}  // namespace
}  // namespace trajan::optimise
