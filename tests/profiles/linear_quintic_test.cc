#include "trajan/profiles/linear_quintic.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/profiles/lfpb_via_points.h"

namespace trajan {
namespace {

using Catch::Matchers::WithinRel;

TEST_CASE("linear-quintic: LFPB's lines, continuous acceleration, the peak exactly the given one (1,000 cases)",
          "[profiles][linear-quintic]") {
  std::mt19937 rng(515);
  std::uniform_real_distribution<double> u(-2.0, 2.0), duration(1.0, 3.0);
  int checked = 0;
  for (int n = 0; n < 1000; ++n) {
    const int points = 2 + n % 5;
    std::vector<double> t{0.0}, q{u(rng)};
    for (int k = 1; k < points; ++k) {
      t.push_back(t.back() + duration(rng));
      q.push_back(u(rng));
    }
    const double peak = 8.0;
    PiecewisePolynomial p = PiecewisePolynomial::constant(Eigen::VectorXd::Zero(1), 0, 1);
    try {
      p = linear_quintic_blends(t, q, peak);
    } catch (const std::exception&) {
      continue;  // blends that would overlap: refused, like LFPB
    }
    std::ostringstream input;
    for (std::size_t k = 0; k < t.size(); ++k) input << "(" << t[k] << ", " << q[k] << ") ";
    INFO(input.str());
    REQUIRE(test::check_continuity(p, 2, 1e-9).empty());
    REQUIRE(test::check_state(p, t.front(), 0, Eigen::VectorXd::Constant(1, q.front()), 1e-12, "start").empty());
    REQUIRE(test::check_state(p, t.back(), 0, Eigen::VectorXd::Constant(1, q.back()), 1e-9, "goal").empty());
    REQUIRE(test::check_state(p, t.back(), 1, Eigen::VectorXd::Zero(1), 1e-9, "rest at the goal").empty());
    REQUIRE(test::check_state(p, t.front(), 2, Eigen::VectorXd::Zero(1), 1e-9, "no acceleration step").empty());
    // The peak |qdd| is the given one (reached in the largest velocity change) and never exceeded.
    REQUIRE(p.peak_abs(2)[0].value <= peak * (1 + 1e-12));
    REQUIRE_THAT(p.peak_abs(2)[0].value, WithinRel(peak, 1e-9));
    // On the lines, the same positions as LFPB's (planned with blend acceleration peak / 1.5).
    if (points > 2) {
      const LfpbViaPointsPlan plan = plan_lfpb_via_points(t, q, peak / 1.5);
      const PiecewisePolynomial lfpb = lfpb_via_points(t, q, peak / 1.5);
      for (std::size_t k = 0; k + 1 < t.size(); ++k) {
        if (plan.linear_duration[k] <= 0.0) continue;
        const double before = k == 0 ? plan.blend_duration[0] : plan.blend_duration[k] / 2.0;
        const double mid = t[k] + before + plan.linear_duration[k] / 2.0;
        REQUIRE(std::abs(p.value(mid)[0] - lfpb.value(mid)[0]) < 1e-9);
      }
    }
    ++checked;
  }
  CHECK(checked > 500);
}

}  // namespace
}  // namespace trajan
