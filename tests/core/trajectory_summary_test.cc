#include "trajan/core/trajectory_summary.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "trajan/profiles/quintic.h"
#include "trajan/profiles/trapezoid.h"

using Catch::Matchers::WithinRel;
using namespace trajan;

TEST_CASE("summary reports peaks and ratios of a rest-to-rest quintic", "[summary]") {
  // Reference README, single-segment closed forms: h = 2 over T = 4.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  const PiecewisePolynomial p = quintic(zero, Eigen::VectorXd::Constant(1, 2.0), zero, zero, zero, zero, 4.0);
  JointLimits limits{Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 1.0),
                     Eigen::VectorXd::Constant(1, 1.0)};
  const TrajectorySummary s = summarise(p, limits, zero, zero);
  CHECK(s.duration == 4.0);
  CHECK_THAT(s.peak_velocity[0], WithinRel(15.0 * 2.0 / (8.0 * 4.0), 1e-14));
  CHECK_THAT(s.peak_acceleration[0], WithinRel(10.0 * 2.0 / (std::sqrt(3.0) * 16.0), 1e-14));
  CHECK_THAT(s.peak_jerk[0], WithinRel(60.0 * 2.0 / 64.0, 1e-14));
  CHECK_THAT(s.ratio_jerk[0], WithinRel(60.0 * 2.0 / 64.0, 1e-14));
  CHECK_THAT(s.max_violation, WithinRel(60.0 * 2.0 / 64.0 - 1.0, 1e-13));
}

TEST_CASE("an acceleration step is an infinite jerk", "[summary]") {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  const PiecewisePolynomial p = trapezoid(0.0, 1.0, 1.0, 2.0);
  const JointLimits limits = JointLimits::unlimited(1);
  const TrajectorySummary s = summarise(p, limits, zero, zero);
  CHECK(std::isinf(s.peak_jerk[0]));
  CHECK(s.ratio_jerk[0] == 0.0);  // no jerk limit: nothing violated
  JointLimits with_jerk = limits;
  with_jerk.jerk[0] = 100.0;
  CHECK(std::isinf(summarise(p, with_jerk, zero, zero).max_violation));
}

TEST_CASE("an acceleration step within the jerk times the rounding of the break times is none", "[summary]") {
  // At 9,607 s a break is known to 1.8e-12 s; under J = 775 the acceleration at it to 1.4e-9, 1.6e-7 of A = 0.0087
  // (a 9,800 s min-time motion stepped by 3e-9, and its result was refused as exceeding the jerk limit).
  const double J = 775.0, t1 = 9607.6, t0 = t1 - 1e-5, t2 = t1 + 1e-5;
  const double a1 = J * (t1 - t0), rounding_step = 1.4e-9;
  const PiecewisePolynomial ramp({t0, t1, t2}, 1, 3, {0.0, 0.0, 0.0, J / 6.0,  //
                                                      0.0, 0.0, (a1 + rounding_step) / 2.0, J / 6.0});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1), end = ramp.derivative(t2, 2);
  const JointLimits limits{Eigen::VectorXd::Constant(1, 1e9), Eigen::VectorXd::Constant(1, 1e9),
                           Eigen::VectorXd::Constant(1, 1000.0)};
  CHECK_THAT(summarise(ramp, limits, zero, end).peak_jerk[0], WithinRel(J, 1e-12));
  const PiecewisePolynomial stepped({t0, t1, t2}, 1, 3, {0.0, 0.0, 0.0, J / 6.0,  //
                                                         0.0, 0.0, (a1 + 1e-6) / 2.0, J / 6.0});
  CHECK(std::isinf(summarise(stepped, limits, zero, stepped.derivative(t2, 2)).peak_jerk[0]));
}
