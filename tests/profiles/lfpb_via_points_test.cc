#include "trajan/profiles/lfpb_via_points.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

TEST_CASE("LFPB with 3 via points: the notes' worked example", "[lfpb-via]") {
  // theta_0 = 1, theta_f = 2.5, |qdd_b| = 4, via points 2, 0.8, 1.2, one second apart.
  const std::vector<double> t = {0, 1, 2, 3, 4}, q = {1.0, 2.0, 0.8, 1.2, 2.5};
  const LfpbViaPointsPlan plan = plan_lfpb_via_points(t, q, 4.0);
  // The notes print two decimals; each figure agrees to half a unit of the last one (0.005).
  CHECK(plan.blend_acceleration == std::vector<double>{4.0, -4.0, 4.0, 4.0, -4.0});
  CHECK_THAT(plan.blend_duration[0], WithinAbs(0.29, 0.005));
  CHECK_THAT(plan.linear_velocity[0], WithinAbs(1.17, 0.005));
  CHECK_THAT(plan.linear_velocity[1], WithinAbs(-1.2, 1e-15));
  CHECK_THAT(plan.blend_duration[1], WithinAbs(0.59, 0.005));
  CHECK_THAT(plan.linear_duration[0], WithinAbs(0.41, 0.005));
  CHECK_THAT(plan.linear_velocity[2], WithinAbs(0.4, 1e-15));
  CHECK_THAT(plan.blend_duration[2], WithinAbs(0.40, 1e-15));
  // t_12: the notes' 0.51 is 1 - 0.59/2 - 0.4/2 = 0.505 from the rounded t_b1; unrounded it is 0.5036.
  CHECK_THAT(plan.linear_duration[1], WithinAbs(1.0 - 0.5 * plan.blend_duration[1] - 0.5 * plan.blend_duration[2], 1e-15));
  CHECK_THAT(plan.linear_duration[1], WithinAbs(0.5036, 5e-5));
  CHECK_THAT(1.0 - 0.59 / 2.0 - 0.4 / 2.0, WithinAbs(0.51, 0.005));
  CHECK_THAT(plan.blend_duration[4], WithinAbs(0.41, 0.005));
  CHECK_THAT(plan.linear_velocity[3], WithinAbs(1.63, 0.005));
  CHECK_THAT(plan.blend_duration[3], WithinAbs(0.31, 0.005));
  CHECK_THAT(plan.linear_duration[3], WithinAbs(0.44, 0.005));
  CHECK_THAT(plan.linear_duration[2], WithinAbs(0.65, 0.005));

  const PiecewisePolynomial p = lfpb_via_points(t, q, 4.0);
  CHECK_THAT(p.value(0.0)[0], WithinRel(1.0, 1e-15));
  CHECK_THAT(p.value(4.0)[0], WithinRel(2.5, 1e-14));
  CHECK(check_continuity(p, 1, 1e-12) == "");
  // It approximates the via points: the blend centred on t_k misses q_k by |qdd_b| t_bk^2 / 8.
  for (int k = 1; k <= 3; ++k) {
    const double miss = 4.0 * plan.blend_duration[k] * plan.blend_duration[k] / 8.0;
    CHECK_THAT(std::abs(p.value(t[k])[0] - q[k]), WithinAbs(miss, 1e-13));
  }
  // Largest miss in this example: at via point 1, 0.1757.
  CHECK_THAT(std::abs(p.value(1.0)[0] - 2.0), WithinAbs(0.1757, 1e-4));
}

TEST_CASE("LFPB via points: blend acceleration too low is an error naming the segment", "[lfpb-via]") {
  CHECK_THROWS_WITH(plan_lfpb_via_points({0, 1, 2}, {0.0, 1.0, 0.0}, 1.0), Contains("first segment (5.1.6)"));
  CHECK_THROWS_WITH(plan_lfpb_via_points({0, 1, 2, 3}, {0.0, 1.0, -1.0, 0.0}, 2.5), Contains("overlap on segment"));
}

TEST_CASE("LFPB via points: a blend the time axis cannot resolve is an error, a negligible one is kept",
          "[lfpb-via]") {
  // The notes' 3-via example with |qdd_b| = 7.8e49 (found by fuzzing `trajan generate`): t_b0 = 1.3e-50 s would leave
  // the velocity jumping from 0 to 1 at the start.
  const std::vector<double> t{0, 1, 2, 3, 4}, q{1.0, 2.0, 0.8, 1.2, 2.5};
  CHECK_THROWS_WITH(lfpb_via_points(t, q, 7.8e49), Contains("the blend at t = 0 s lasts 1.28205e-50 s"));
  CHECK_THROWS_WITH(lfpb_via_points(t, q, 1e13), Contains("too short for the time axis"));
  // Two lines of almost the same speed (the goal one ulp above 2): the via blend lasts 4.4e-17 s and is dropped, its
  // velocity change of 4.4e-16 within rounding.
  const PiecewisePolynomial p = lfpb_via_points({0, 1, 2}, {0.0, 1.0, std::nextafter(2.0, 3.0)}, 10.0);
  CHECK_THAT(p.value(2.0)[0], WithinAbs(2.0, 1e-12));
  CHECK_THAT(p.derivative(2.0, 1)[0], WithinAbs(0.0, 1e-9));
}

TEST_CASE("LFPB through via points on 1,000 random cases", "[lfpb-via][random]") {
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> q(-5.0, 5.0), d(0.5, 3.0);
  int checked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int vias = 1 + trial % 5;
    std::vector<double> t{0.0}, x{q(rng)};
    for (int k = 0; k <= vias; ++k) {
      t.push_back(t.back() + d(rng));
      x.push_back(q(rng));
    }
    // Large enough that no blends overlap: each blend lasts at most |dv| / ab <= 2 * 10 / 0.5 / ab.
    const double ab = 400.0;
    INFO("trial " << trial << ": " << vias << " via points, first position " << x[0]);
    const PiecewisePolynomial p = lfpb_via_points(t, x, ab);
    const LfpbViaPointsPlan plan = plan_lfpb_via_points(t, x, ab);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
    CHECK_THAT(p.end_time(), WithinRel(t.back(), 1e-13));
    CHECK(check_state(p, t.front(), 0, Eigen::VectorXd::Constant(1, x.front()), 1e-12, "start") == "");
    CHECK(check_state(p, t.back(), 0, Eigen::VectorXd::Constant(1, x.back()), 1e-11, "goal") == "");
    CHECK(check_state(p, t.back(), 1, zero, 1e-11, "goal velocity") == "");
    CHECK(check_continuity(p, 1, 1e-10) == "");
    CHECK(check_derivatives_by_finite_differences(p) == "");
    JointLimits limits = JointLimits::unlimited(1);
    limits.acceleration[0] = ab;
    CHECK(check_limits(p, limits, 2, 1e-9) == "");
    for (int k = 1; k <= vias; ++k) {
      const double miss = ab * plan.blend_duration[k] * plan.blend_duration[k] / 8.0;
      CHECK_THAT(std::abs(p.value(t[k])[0] - x[k]), WithinAbs(miss, 1e-10));
    }
    ++checked;
  }
  CHECK(checked == 1000);
}
