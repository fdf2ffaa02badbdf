#include "trajan/profiles/linear_quintic.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"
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

TEST_CASE("blends of a given duration: every blend lasts t_b, the interior lines pass the via points at their times, "
          "parabolic and quintic (500 cases)", "[profiles][linear-quintic]") {
  std::mt19937 rng(5151);
  std::uniform_real_distribution<double> u(-2.0, 2.0), duration(1.0, 3.0), blend(0.05, 0.9);
  int built = 0;
  for (int n = 0; n < 500; ++n) {
    const int points = 2 + n % 5;
    std::vector<double> t{0.0}, q{u(rng)};
    for (int k = 1; k < points; ++k) {
      t.push_back(t.back() + duration(rng));
      q.push_back(u(rng));
    }
    const double tb = points == 2 ? blend(rng) * (t[1] - t[0]) / 2.0 : blend(rng);
    std::ostringstream input;
    for (std::size_t k = 0; k < t.size(); ++k) input << "(" << t[k] << ", " << q[k] << ") ";
    input << "t_b = " << tb;
    INFO(input.str());
    for (BlendShape shape : {BlendShape::kParabolic, BlendShape::kQuintic}) {
      PiecewisePolynomial p = PiecewisePolynomial::constant(Eigen::VectorXd::Zero(1), 0, 1);
      try {
        p = lines_and_blends_of_duration(t, q, tb, shape);
      } catch (const InvalidInput& e) {
        REQUIRE_THAT(e.what(), Catch::Matchers::Contains("blends overlap"));  // too long for a segment: refused
        continue;
      }
      ++built;
      REQUIRE(test::check_continuity(p, shape == BlendShape::kQuintic ? 2 : 1, 1e-9).empty());
      REQUIRE(test::check_state(p, t.front(), 0, Eigen::VectorXd::Constant(1, q.front()), 1e-12, "start").empty());
      REQUIRE(test::check_state(p, t.back(), 0, Eigen::VectorXd::Constant(1, q.back()), 1e-9, "goal").empty());
      REQUIRE(test::check_state(p, t.back(), 1, Eigen::VectorXd::Zero(1), 1e-9, "rest at the goal").empty());
      // Rest until nothing: the first blend ends at t_0 + t_b, the last starts at t_n - t_b; at rest on the lines
      // (zero acceleration) everywhere between blends.
      REQUIRE(std::abs(p.derivative(t.front() + tb + 1e-9, 2)[0]) < 1e-6);
      REQUIRE(std::abs(p.derivative(t.back() - tb - 1e-9, 2)[0]) < 1e-6);
      for (std::size_t k = 1; k + 1 < t.size(); ++k) {
        // Blend k spans t_k +- t_b / 2: the acceleration is zero just outside it, on both lines.
        REQUIRE(std::abs(p.derivative(t[k] - tb / 2 - 1e-9, 2)[0]) < 1e-6);
        REQUIRE(std::abs(p.derivative(t[k] + tb / 2 + 1e-9, 2)[0]) < 1e-6);
        // The lines meet at (t_k, q_k): extend the outgoing line back to t_k.
        const double after = t[k] + tb / 2 + 1e-9;
        const double on_line = p.value(after)[0] - p.derivative(after, 1)[0] * (after - t[k]);
        REQUIRE(std::abs(on_line - q[k]) < 1e-9);
      }
    }
  }
  CHECK(built > 800);
  CHECK_THROWS_WITH(lines_and_blends_of_duration({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}, 2.5, BlendShape::kQuintic),
                    Catch::Matchers::Contains("blend duration 2.5 s must be positive and shorter than twice the first"));
  CHECK_THROWS_WITH(lines_and_blends_of_duration({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0}, 1.5, BlendShape::kQuintic),
                    Catch::Matchers::Contains("LFPB blends overlap on segment 0"));
  CHECK_THROWS_WITH(lines_and_blends_of_duration({0.0, 1.0}, {0.0, 1.0}, 0.6, BlendShape::kParabolic),
                    Catch::Matchers::Contains("blend duration 0.6 s exceeds half the move's duration, 0.5 s"));
}

}  // namespace
}  // namespace trajan
