#include "trajan/core/polynomial.h"

#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <random>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
namespace poly = trajan::polynomial;

TEST_CASE("polynomial evaluates values and derivatives", "[polynomial]") {
  const std::vector<double> c = {1.0, -2.0, 3.0, 4.0};  // 1 - 2x + 3x^2 + 4x^3
  CHECK_THAT(poly::evaluate(c, 2.0), WithinRel(1.0 - 4.0 + 12.0 + 32.0, 1e-15));
  CHECK_THAT(poly::evaluate(c, 2.0, 1), WithinRel(-2.0 + 12.0 + 48.0, 1e-15));
  CHECK_THAT(poly::evaluate(c, 2.0, 2), WithinRel(6.0 + 48.0, 1e-15));
  CHECK_THAT(poly::evaluate(c, 2.0, 3), WithinRel(24.0, 1e-15));
  CHECK(poly::evaluate(c, 2.0, 4) == 0.0);
  CHECK(poly::derivative(c, 2) == std::vector<double>{6.0, 24.0});
}

TEST_CASE("Taylor shift re-expands about a new origin", "[polynomial]") {
  const std::vector<double> c = {0.5, 1.5, -2.0, 0.25, 3.0};
  const std::vector<double> s = poly::shifted(c, 0.7);
  for (double y : {-1.0, 0.0, 0.3, 2.0}) {
    CHECK_THAT(poly::evaluate(s, y), WithinRel(poly::evaluate(c, y + 0.7), 1e-13));
  }
}

TEST_CASE("real roots of products of known linear factors", "[polynomial]") {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> root(-1.0, 2.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const int degree = 1 + trial % 5;
    std::vector<double> roots, c = {1.0};
    for (int k = 0; k < degree; ++k) {
      const double r = root(rng);
      roots.push_back(r);
      std::vector<double> next(c.size() + 1, 0.0);  // c * (x - r)
      for (std::size_t i = 0; i < c.size(); ++i) {
        next[i + 1] += c[i];
        next[i] -= r * c[i];
      }
      c = next;
    }
    std::sort(roots.begin(), roots.end());
    const std::vector<double> found = poly::real_roots(c, -1.0, 2.0);
    INFO("trial " << trial << ", degree " << degree);
    // Roots closer than ~1e-5 are ill-conditioned; count only well separated sets.
    bool separated = true;
    for (std::size_t k = 1; k < roots.size(); ++k) separated = separated && roots[k] - roots[k - 1] > 1e-3;
    if (!separated) continue;
    REQUIRE(found.size() == roots.size());
    for (std::size_t k = 0; k < roots.size(); ++k) CHECK_THAT(found[k], WithinAbs(roots[k], 1e-9));
  }
}

TEST_CASE("real roots respect the interval and degenerate cases", "[polynomial]") {
  CHECK(poly::real_roots(std::vector<double>{1.0, 0.0, 1.0}, -10, 10).empty());  // x^2 + 1
  CHECK(poly::real_roots(std::vector<double>{0.0, 0.0}, 0, 1).empty());          // zero polynomial
  CHECK(poly::real_roots(std::vector<double>{5.0}, 0, 1).empty());
  const auto r = poly::real_roots(std::vector<double>{-1.0, 0.0, 1.0, 0.0}, 0.0, 1.0);  // x^2 - 1, trailing zero
  REQUIRE(r.size() == 1);
  CHECK(r[0] == 1.0);
  const auto double_root = poly::real_roots(std::vector<double>{0.0, 0.0, 1.0}, -1.0, 1.0);  // x^2
  REQUIRE(double_root.size() == 1);
  CHECK(double_root[0] == 0.0);
}

TEST_CASE("quartic roots are found at any scale of the roots (the closed form's thresholds are relative)",
          "[polynomial]") {
  // Four well-separated roots scaled by 1e-70 ... 1e70 (their product, the constant coefficient, stays a normal
  // double): each is found to 1e-12 of the scale. Absolute thresholds took a 1e-5 s ramp's linear coefficient for zero
  // and returned the wrong roots.
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-70.0, 70.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, trial <= 20 ? -70.0 + 7.0 * trial : exponent(rng));
    std::array<double, 4> roots{};
    for (int k = 0; k < 4; ++k) roots[k] = (unit(rng) + 2.5 * k - 4.0) * scale;  // at least 0.5 scale apart
    std::array<double, 5> c{1.0, 0.0, 0.0, 0.0, 0.0};  // ascending powers of (x - r0)(x - r1)(x - r2)(x - r3)
    for (int k = 0; k < 4; ++k) {
      for (int i = k + 1; i >= 1; --i) c[i] = c[i - 1] - roots[k] * c[i];
      c[0] = -roots[k] * c[0];
    }
    std::array<double, 4> found{};
    const int n = poly::real_roots_quartic(c, -10.0 * scale, 10.0 * scale, found);
    INFO("trial " << trial << ", scale " << scale << ", roots " << roots[0] << " " << roots[1] << " " << roots[2]
                  << " " << roots[3]);
    REQUIRE(n == 4);
    for (int k = 0; k < 4; ++k) CHECK_THAT(found[k], WithinAbs(roots[k], 1e-12 * scale));
  }
}

TEST_CASE("quartic roots: a resolvent with a double root (t^4 + c2 t^2 + c1 t, a close pair of roots at zero)",
          "[polynomial]") {
  // The jerk-limited solver's quartic between equal boundary velocities (a random search's case, exact
  // coefficients): Ferrari's resolvent m (m + c2 / 2)^2 ~ c1^2 / 8 has a double root at -c2 / 2, where a Newton step
  // of the cubic's polish jumped to -0.14 and the quartic was taken to have no real roots at all; the root is
  // sqrt(-c2) plus the small correction of c1.
  const double c1 = -12.260328549936185, c2 = -978596.69998690707;
  std::array<double, 4> found{};
  const int n = poly::real_roots_quartic({-0.0, c1, c2, 0.0, 1.0}, 0.0, 242167.47193758172, found);
  REQUIRE(n >= 1);
  const double root = found[n - 1];
  CHECK_THAT(root, WithinAbs(std::sqrt(-c2) - c1 / (2.0 * -c2), 1e-9 * std::sqrt(-c2)));
  CHECK(std::abs(root * root * root + c2 * root + c1) <= 1e-12 * -c2 * root);
}

TEST_CASE("quartic roots: a root far below the quartic's scale is found (its trace in the resolvent is rounding)",
          "[polynomial][random]") {
  // The jerk-limited solver's no-limit quartic for boundary states just off what one ramp reaches (a min-time random
  // search's case): t^4 + 0.09 t^2 - 2.6e-10 t - 5.3e-20 has a real root at 3.07e-9, which the closed form turned
  // into a complex pair, and no profile was found.
  const std::array<double, 5> c{-5.3332825941292681e-20, -2.5923511717659295e-10, 0.089978858873426618, 0.0, 1.0};
  std::array<double, 4> found{};
  const int n = poly::real_roots_quartic(c, 0.0, 94.954779038711422, found);
  REQUIRE(n == 1);
  const double r = (-c[1] + std::sqrt(c[1] * c[1] - 4.0 * c[2] * c[0])) / (2.0 * c[2]);  // t^4 is 1e-35 there
  CHECK_THAT(found[0], WithinRel(r, 1e-12));
  // The class, as the solver's: (t - s)(t - u)(t^2 + b t + d), two real roots s > 0 > u far below the scale w of
  // the complex pair, b = s + u (no cubic term); the interval [0, 2 w] holds s alone.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double w = std::pow(10.0, 6.0 * unit(rng) - 3.0), small = w * std::pow(10.0, -4.0 - 8.0 * unit(rng));
    const double u = -small * (0.01 + unit(rng)), b = small + u, d = w * w * (0.3 + unit(rng));
    // (t^2 - (s + u) t + s u)(t^2 + b t + d)
    const double e1 = -(small + u), e0 = small * u;
    const std::array<double, 5> q{e0 * d, e0 * b + e1 * d, e0 + e1 * b + d, e1 + b, 1.0};
    INFO("w " << w << " small root " << small << " u " << u << " b " << b << " d " << d);
    std::array<double, 4> roots{};
    const int count = poly::real_roots_quartic(q, 0.0, 2.0 * w, roots);
    REQUIRE(count == 1);
    CHECK_THAT(roots[0], WithinRel(small, 1e-6));
  }
}

TEST_CASE("quartic roots on an interval: every root inside is found, also where the interval holds none",
          "[polynomial][random]") {
  // The solver returns at once where the Budan-Fourier sign counts at the interval's ends agree: a known factorisation
  // (real roots and complex pairs) on random intervals checks that no root inside is lost by that shortcut.
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> real_count(0, 2);
  for (int trial = 0; trial < 20000; ++trial) {
    const double scale = std::pow(10.0, 3.0 * unit(rng));
    std::vector<double> real_roots;
    std::array<double, 5> c{1.0, 0.0, 0.0, 0.0, 0.0};
    int degree = 0;
    const auto multiply = [&](double f0, double f1, double f2) {  // c <- c * (f0 + f1 x + f2 x^2)
      std::array<double, 5> out{};
      for (int i = 0; i <= degree; ++i) {
        out[i] += c[i] * f0;
        out[i + 1] += c[i] * f1;
        if (f2 != 0.0) out[i + 2] += c[i] * f2;
      }
      c = out;
      degree += f2 != 0.0 ? 2 : 1;
    };
    const int pairs_of_real = real_count(rng);
    for (int k = 0; k < 2; ++k) {
      const double centre = 3.0 * unit(rng) * scale;
      if (k < pairs_of_real) {
        const double half = (0.05 + std::abs(unit(rng))) * scale;
        real_roots.push_back(centre - half);
        real_roots.push_back(centre + half);
        multiply((centre - half) * (centre + half), -2.0 * centre, 1.0);
      } else {
        const double imaginary = (0.01 + std::abs(unit(rng))) * scale;  // x^2 - 2 re x + re^2 + im^2
        multiply(centre * centre + imaginary * imaginary, -2.0 * centre, 1.0);
      }
    }
    double lo = 4.0 * unit(rng) * scale, hi = 4.0 * unit(rng) * scale;
    if (lo > hi) std::swap(lo, hi);
    std::vector<double> inside;
    bool near_an_end = false;
    for (const double r : real_roots) {
      if (r >= lo && r <= hi) inside.push_back(r);
      near_an_end |= std::min(std::abs(r - lo), std::abs(r - hi)) < 1e-9 * scale;
    }
    if (near_an_end) continue;
    std::sort(inside.begin(), inside.end());
    std::array<double, 4> found{};
    const int n = poly::real_roots_quartic(c, lo, hi, found);
    INFO("trial " << trial << ", coefficients " << c[0] << " " << c[1] << " " << c[2] << " " << c[3] << " " << c[4]
                  << ", interval [" << lo << ", " << hi << "]");
    REQUIRE(n == static_cast<int>(inside.size()));
    for (int k = 0; k < n; ++k) CHECK_THAT(found[k], WithinAbs(inside[k], 1e-9 * scale));
  }
}
