#pragma once

// The NLP of the jerk-limited path parameterisation (jerk_limited_parameterisation.h states it): variables sdot_i,
// sddot_i at the N + 1 grid points and the N interval durations h_i, s(t) cubic on each interval. Besides the rows
// stated there, sdot at each interval's midpoint lies between 0 and the smaller of its ends' bounds (the velocity
// limits and the speed limit): bounded at the grid points only, the optimum bulged sdot between them (17 % above a
// feed on a mill program's moves), which the final slow-down then had to take back. Every row is
// divided by its limit (or scale), so that Ipopt's absolute tolerances are relative ones. Exact Jacobian and exact
// Hessian of the Lagrangian (the rows are polynomials in the variables, friction aside).

#include <array>
#include <utility>
#include <vector>

#include "trajan/optimise/nlp.h"
#include "trajan/path/path_grid.h"
#include "trajan/path/time_optimal_parameterisation.h"

namespace trajan {

class JerkLimitedTranscription : public optimise::Nlp {
 public:
  // The start: TOPP-RA's profile on this grid, sdot^2 at the points and the interval durations; half of these are
  // the durations' lower bounds (the jerk limits only slow the path down, and the bound keeps the jerk rows' 1 / h
  // away from zero).
  struct Seed {
    std::vector<double> x, durations;
  };
  JerkLimitedTranscription(const std::vector<GridPoint>& grid, const JointLimits& limits, const Robot* robot,
                           Seed seed);

  int num_variables() const override { return 3 * intervals_ + 2; }
  int num_constraints() const override { return static_cast<int>(rows_.size()); }
  void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd initial_point() const override;
  double objective(const Eigen::VectorXd& z) const override;
  Eigen::VectorXd objective_gradient(const Eigen::VectorXd& z) const override;
  Eigen::VectorXd constraints(const Eigen::VectorXd& z) const override;
  std::vector<std::pair<int, int>> jacobian_structure() const override;
  Eigen::VectorXd jacobian_values(const Eigen::VectorXd& z) const override;
  std::vector<std::pair<int, int>> hessian_structure() const override;
  Eigen::VectorXd hessian_values(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda) const override;

  // Where the variables lie in z.
  int v(int i) const { return i; }                          // sdot at grid point i
  int w(int i) const { return intervals_ + 1 + i; }         // sddot at grid point i
  int h(int i) const { return 2 * (intervals_ + 1) + i; }  // the duration of interval i

 private:
  enum class Kind { position, speed, mid_speed, acceleration, torque, jerk_start, jerk_end };
  struct Row {
    Kind kind;
    int i;      // grid point (acceleration, torque) or interval (the others)
    int joint;  // -1 for position, speed and mid_speed
  };
  double mid_speed_bound(int i) const;  // of interval i: the smaller of its ends' bounds on sdot
  // A row's value and derivatives: with respect to the variables of columns(), and its second derivatives at the
  // Hessian entries of hessian_entries(), in the same order.
  struct Derivatives {
    std::array<double, 5> first{};
    std::array<double, 6> second{};
  };

  std::array<int, 5> columns(const Row& r) const;
  std::array<int, 6> hessian_entries(const Row& r) const;
  double evaluate(const Row& r, const Eigen::VectorXd& z, Derivatives* d) const;
  double step(int i) const { return grid_[i + 1].s - grid_[i].s; }
  double seed_acceleration(int i) const;
  // The Hessian's entries: (v_i, v_i) and (w_i, v_i) of every grid point, then (h_i, v_i), (h_i, w_i),
  // (h_i, w_{i+1}), (h_i, h_i) of every interval.
  int point_entry(int i, int k) const { return 2 * i + k; }
  int interval_entry(int i, int k) const { return 2 * (intervals_ + 1) + 4 * i + k; }

  const std::vector<GridPoint>& grid_;
  const JointLimits& limits_;
  const Robot* robot_;
  const Seed seed_;
  const int n_, intervals_;
  std::vector<Row> rows_;
  double speed_scale_ = 1e-300;  // TOPP-RA's top path speed
};

}  // namespace trajan
