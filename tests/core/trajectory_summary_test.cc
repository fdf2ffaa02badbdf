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
