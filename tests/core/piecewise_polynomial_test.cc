#include "trajan/core/piecewise_polynomial.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"
#include "trajan/core/segment_builder.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using trajan::InvalidInput;
using trajan::PiecewisePolynomial;

namespace {

// Two joints, two segments: joint 1 is t^3 on [0, 1] then 1 + 3 tau on [1, 3]; joint 2 is a parabola throughout.
PiecewisePolynomial example() {
  return PiecewisePolynomial({0.0, 1.0, 3.0}, 2, 3,
                             {0, 0, 0, 1, /**/ 0, 1, -1, 0,
                              1, 3, 0, 0, /**/ 0, -1, -1, 0});
}

PiecewisePolynomial random_trajectory(std::mt19937& rng, int joints, int segments, int degree) {
  std::uniform_real_distribution<double> u(-2.0, 2.0), length(0.1, 2.0);
  std::vector<double> breaks{u(rng)};
  for (int k = 0; k < segments; ++k) breaks.push_back(breaks.back() + length(rng));
  std::vector<double> c(static_cast<std::size_t>(segments) * joints * (degree + 1));
  for (double& x : c) x = u(rng);
  return PiecewisePolynomial(breaks, joints, degree, c);
}

}  // namespace

TEST_CASE("piecewise polynomial evaluates on the right segment", "[piecewise]") {
  const PiecewisePolynomial p = example();
  CHECK(p.num_joints() == 2);
  CHECK(p.num_segments() == 2);
  CHECK(p.segment_index(-1.0) == 0);
  CHECK(p.segment_index(1.0) == 1);
  CHECK(p.segment_index(5.0) == 1);
  CHECK_THAT(p.value(0.5)[0], WithinRel(0.125, 1e-15));
  CHECK_THAT(p.value(2.0)[0], WithinRel(4.0, 1e-15));
  CHECK_THAT(p.derivative(0.5, 3)[0], WithinRel(6.0, 1e-15));
  CHECK_THAT(p.derivative(2.0, 1)[1], WithinRel(-1.0 - 2.0, 1e-15));
}

TEST_CASE("piecewise polynomial rejects malformed input with a message", "[piecewise]") {
  CHECK_THROWS_WITH(PiecewisePolynomial({0.0, 0.0}, 1, 0, {1.0}), Contains("increase strictly"));
  CHECK_THROWS_WITH(PiecewisePolynomial({0.0, 1.0}, 1, 1, {1.0}), Contains("needs 2 coefficients, got 1"));
  CHECK_THROWS_WITH(PiecewisePolynomial({0.0, NAN}, 1, 0, {1.0}), Contains("must be finite"));
  CHECK_THROWS_AS(example().time_scaled(0.0), InvalidInput);
  CHECK_THROWS_AS(example().sample(-1.0), InvalidInput);
  CHECK_THROWS_WITH(example().sample(1e7), Contains("more than the 10000000 joint-samples trajan writes"));
  CHECK_THROWS_WITH(example().time_scaled(1e12).sample(1e6), Contains("too many samples"));
}

TEST_CASE("peaks are exact: interior extremum and one-sided values at breaks", "[piecewise]") {
  // q = sin-like quintic: peak velocity of the quintic 10-15-6 is 15/8 at t = 1/2.
  const PiecewisePolynomial p({0.0, 1.0}, 1, 5, {0, 0, 0, 10, -15, 6});
  const auto v = p.peak_abs(1);
  CHECK_THAT(v[0].value, WithinRel(15.0 / 8.0, 1e-15));
  CHECK_THAT(v[0].time, WithinAbs(0.5, 1e-12));
  CHECK_THAT(p.peak_abs(2)[0].value, WithinRel(10.0 / std::sqrt(3.0), 1e-14));
  CHECK_THAT(p.peak_abs(3)[0].value, WithinRel(60.0, 1e-14));
  // example(): joint 1's velocity is 3 on both sides of t = 1; its acceleration jumps from 6 to 0.
  const PiecewisePolynomial e = example();
  CHECK_THAT(e.peak_abs(2)[0].value, WithinRel(6.0, 1e-15));
  CHECK_THAT(e.max_jump(2)[0], WithinRel(6.0, 1e-15));
  CHECK(e.max_jump(1)[0] == 0.0);
}

TEST_CASE("peaks match dense sampling on random trajectories", "[piecewise][random]") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 1000; ++trial) {
    const PiecewisePolynomial p = random_trajectory(rng, 2, 1 + trial % 4, 2 + trial % 4);
    for (int order = 0; order <= 2; ++order) {
      const auto peaks = p.peak_abs(order);
      for (int i = 0; i < 2; ++i) {
        double sampled = 0.0;
        for (int k = 0; k < p.num_segments(); ++k) {
          for (int s = 0; s <= 2000; ++s) {
            const double t = p.breaks()[k] + (p.breaks()[k + 1] - p.breaks()[k]) * s / 2000.0;
            sampled = std::max(sampled, std::abs(p.derivative_on_segment(k, t, order)[i]));
          }
        }
        INFO("trial " << trial << " order " << order << " joint " << i);
        // Exact peak is never below the sampled one, and sampling comes within its resolution of it.
        CHECK(peaks[i].value >= sampled * (1.0 - 1e-12));
        CHECK(peaks[i].value <= sampled * (1.0 + 1e-3) + 1e-9);
      }
    }
  }
}

TEST_CASE("sampling matches pointwise evaluation and ends at the end time", "[piecewise]") {
  std::mt19937 rng(11);
  const PiecewisePolynomial p = random_trajectory(rng, 3, 4, 5);
  const trajan::TrajectorySamples s = p.sample(100.0);
  CHECK(s.t[0] == p.start_time());
  CHECK(s.t[s.t.size() - 1] == p.end_time());
  for (int n = 0; n < s.t.size(); ++n) {
    for (int order = 0; order < 4; ++order) {
      const Eigen::VectorXd expected = p.derivative(s.t[n], order);
      for (int i = 0; i < 3; ++i) {
        REQUIRE_THAT(s.derivative[order](n, i), WithinAbs(expected[i], 1e-9 * std::max(1.0, std::abs(expected[i]))));
      }
    }
  }
  // A duration that is a whole number of periods gets no extra end sample.
  const PiecewisePolynomial unit({0.0, 1.0}, 1, 1, {0.0, 1.0});
  CHECK(unit.sample(10.0).t.size() == 11);
}

TEST_CASE("time scaling, shifting, joining and stacking preserve the motion", "[piecewise]") {
  const PiecewisePolynomial p = example();
  const PiecewisePolynomial slow = p.time_scaled(2.0);
  CHECK(slow.end_time() == 6.0);
  CHECK_THAT(slow.value(3.0)[0], WithinRel(p.value(1.5)[0], 1e-14));
  CHECK_THAT(slow.derivative(3.0, 1)[0], WithinRel(p.derivative(1.5, 1)[0] / 2.0, 1e-14));
  CHECK_THAT(slow.derivative(1.0, 2)[1], WithinRel(p.derivative(0.5, 2)[1] / 4.0, 1e-14));

  const PiecewisePolynomial joined = p.followed_by(p.shifted_to(-5.0));
  CHECK(joined.num_segments() == 4);
  CHECK(joined.end_time() == 6.0);
  CHECK_THAT(joined.value(4.0)[0], WithinRel(p.value(1.0)[0], 1e-14));

  const PiecewisePolynomial a({0.0, 0.4, 2.0}, 1, 2, {1, 2, 3, 0, 0, 1});
  const PiecewisePolynomial b({0.0, 1.0, 1.5, 2.0}, 1, 1, {5, 1, 6, 2, 7, 3});
  const PiecewisePolynomial stacked = PiecewisePolynomial::stack({a, b});
  CHECK(stacked.breaks() == std::vector<double>{0.0, 0.4, 1.0, 1.5, 2.0});
  for (double t : {0.1, 0.5, 1.2, 1.9}) {
    CHECK_THAT(stacked.value(t)[0], WithinRel(a.value(t)[0], 1e-14));
    CHECK_THAT(stacked.value(t)[1], WithinRel(b.value(t)[0], 1e-14));
  }
  CHECK_THROWS_WITH(PiecewisePolynomial::stack({a, b.time_scaled(2.0)}), Contains("cannot stack joint 2"));
}

TEST_CASE("pieces shorter than the rounding of their time are dropped, not left as equal breaks", "[piecewise]") {
  // A 3.5e-15 s piece appended at 6924 s (whose rounding is 9e-13 s), as the min-time search's segments were.
  const PiecewisePolynomial long_motion({0.0, 6924.19}, 1, 1, {0.0, 1.0});
  const PiecewisePolynomial tiny({0.0, 3.5e-15, 1.0}, 1, 1, {6924.19, 1.0, 6924.19, 2.0});
  const PiecewisePolynomial joined = long_motion.followed_by(tiny);
  CHECK(joined.breaks() == std::vector<double>{0.0, 6924.19, 6924.19 + 1.0});
  CHECK_THAT(joined.derivative(6924.5, 1)[0], WithinRel(2.0, 1e-15));
  trajan::SegmentBuilder builder(6924.19);
  builder.add(1e-13, {1.0, 1.0});
  builder.add(1.0, {1.0, 2.0});
  CHECK(builder.build().breaks() == std::vector<double>{6924.19, 6924.19 + 1.0});
  const PiecewisePolynomial sub_ulp({0.0, 1.0}, 1, 0, {1.0});
  CHECK(sub_ulp.followed_by(sub_ulp).num_segments() == 2);
  // Joints whose builders dropped a last piece of 1e-14 s still stack (an NLopt min-time iterate's did not).
  const PiecewisePolynomial full({0.0, 2.28655}, 1, 1, {0.0, 1.0}), short_by_a_piece({0.0, 2.28655 - 1e-14}, 1, 1,
                                                                                     {1.0, 0.0});
  const PiecewisePolynomial stacked = PiecewisePolynomial::stack({full, short_by_a_piece});
  CHECK(stacked.end_time() == 2.28655);
  CHECK_THAT(stacked.value(2.28655)[0], WithinRel(2.28655, 1e-15));
  CHECK(stacked.value(2.28655)[1] == 1.0);
}
