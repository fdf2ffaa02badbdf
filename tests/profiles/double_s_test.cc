#include "trajan/profiles/double_s.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

namespace {

struct BookExample {
  const char* name;
  double v0, v1, vmax, amax, jmax;
  double Ta, Tv, Td, Tj1, Tj2, vlim, alima, alimd, T;
};

// ../shared/reference/README.md, Biagiotti & Melchiorri 2008 §3.4, q0 = 0, q1 = 10 (4 decimals printed).
const BookExample kBook[] = {
    {"Ex 3.9", 1, 0, 5, 10, 30, 0.7333, 1.1433, 0.8333, 0.3333, 0.3333, 5, 10, -10, 2.7100},
    {"Ex 3.10", 1, 0, 10, 10, 30, 1.0747, 0, 1.1747, 0.3333, 0.3333, 8.4136, 10, -10, 2.2494},
    {"Ex 3.11", 7, 0, 10, 10, 30, 0.4666, 0, 1.4718, 0.2321, 0.2321, 8.6329, 6.9641, -6.9641, 1.9384},
    {"Ex 3.12", 7.5, 0, 10, 10, 30, 0, 0, 2.6667, 0, 0.0973, 7.5, 0, -2.9190, 2.6667},
    {"Ex 3.13", 0, 0, 10, 20, 30, 1.1006, 0, 1.1006, 0.5503, 0.5503, 9.0856, 16.5096, -16.5096, 2.2013},
};

// Rest-to-rest minimum time, written from the case analysis rather than the book's algorithm: the fastest motion
// saturates what it can of jerk, acceleration and velocity, in that order.
double minimum_rest_to_rest_time(double h, double v, double a, double j) {
  const double ta = (v * j >= a * a) ? v / a + a / j : 2.0 * std::sqrt(v / j);  // time to reach v from rest
  if (h >= v * ta) return h / v + ta;                                           // cruise at v
  if (h >= 2.0 * a * a * a / (j * j)) {
    const double tj = a / j;                                                    // amax reached, v not
    return 2.0 * (tj + std::sqrt(tj * tj + 4.0 * h / a)) / 2.0;
  }
  return 4.0 * std::cbrt(h / (2.0 * j));                                        // pure jerk bang-bang
}

void check_profile(const DoubleSInput& in, double tol) {
  const DoubleSProfile plan = plan_double_s(in);
  const PiecewisePolynomial p = double_s(plan);
  const double T = p.end_time();
  CHECK_THAT(T, WithinRel(plan.duration(), 1e-12));
  CHECK(check_state(p, 0.0, 0, Eigen::VectorXd::Constant(1, in.q0), tol, "start") == "");
  CHECK(check_state(p, 0.0, 1, Eigen::VectorXd::Constant(1, in.v0), tol, "start velocity") == "");
  CHECK(check_state(p, 0.0, 2, Eigen::VectorXd::Zero(1), tol, "start acceleration") == "");
  CHECK(check_state(p, T, 0, Eigen::VectorXd::Constant(1, in.q1), tol, "goal") == "");
  CHECK(check_state(p, T, 1, Eigen::VectorXd::Constant(1, in.v1), tol, "goal velocity") == "");
  CHECK(check_state(p, T, 2, Eigen::VectorXd::Zero(1), tol, "goal acceleration") == "");
  CHECK(check_continuity(p, 2, 1e-9) == "");
  CHECK(check_derivatives_by_finite_differences(p) == "");
  JointLimits limits{Eigen::VectorXd::Constant(1, in.vmax), Eigen::VectorXd::Constant(1, in.amax),
                     Eigen::VectorXd::Constant(1, in.jmax)};
  CHECK(check_limits(p, limits, 3, 1e-9) == "");
}

}  // namespace

TEST_CASE("double-S reproduces the book's examples", "[double-s]") {
  for (const BookExample& ex : kBook) {
    INFO(ex.name);
    const DoubleSInput in{.q0 = 0, .q1 = 10, .v0 = ex.v0, .v1 = ex.v1, .vmax = ex.vmax, .amax = ex.amax,
                          .jmax = ex.jmax};
    const DoubleSProfile p = plan_double_s(in);
    CHECK_THAT(p.Ta, WithinAbs(ex.Ta, 1e-4));
    CHECK_THAT(p.Tv, WithinAbs(ex.Tv, 1e-4));
    CHECK_THAT(p.Td, WithinAbs(ex.Td, 1e-4));
    CHECK_THAT(p.Tj1, WithinAbs(ex.Tj1, 1e-4));
    CHECK_THAT(p.Tj2, WithinAbs(ex.Tj2, 1e-4));
    CHECK_THAT(p.vlim, WithinAbs(ex.vlim, 1e-4));
    CHECK_THAT(p.alima, WithinAbs(ex.alima, 1e-4));
    CHECK_THAT(p.alimd, WithinAbs(ex.alimd, 1e-4));
    CHECK_THAT(p.duration(), WithinAbs(ex.T, 1e-4));
    check_profile(in, 1e-10);
  }
}

TEST_CASE("double-S: the acceleration-only branch (Td < 0) mirrors Ex 3.12", "[double-s]") {
  // Ex 3.12 run backwards in time: from rest to v1 = 7.5 over 10, so only an acceleration phase fits (B&M (3.27)).
  const DoubleSInput in{.q0 = 0, .q1 = 10, .v0 = 0, .v1 = 7.5, .vmax = 10, .amax = 10, .jmax = 30};
  const DoubleSProfile p = plan_double_s(in);
  CHECK(p.Td == 0.0);
  CHECK(p.Tj2 == 0.0);
  CHECK_THAT(p.Ta, WithinAbs(2.6667, 1e-4));
  CHECK_THAT(p.Tj1, WithinAbs(0.0973, 1e-4));
  CHECK_THAT(p.alima, WithinAbs(2.9190, 1e-4));
  check_profile(in, 1e-12);
}

TEST_CASE("double-S deceleration phase equals the corrected formulas of erratum 3", "[double-s]") {
  const DoubleSProfile p = plan_double_s({.q0 = 0, .q1 = 10, .v0 = 1, .v1 = 0, .vmax = 5, .amax = 10, .jmax = 30});
  const PiecewisePolynomial traj = double_s(p);
  const double T = p.duration(), Td = p.Td, Tj2 = p.Tj2, Ta = p.Ta, Tj1 = p.Tj1, j = 30, q0 = 0, q1 = 10;
  const double v0 = 1, v1 = 0, vlim = p.vlim, alimd = std::abs(p.alimd), alima = p.alima;
  for (int n = 0; n <= 200; ++n) {
    const double t = T * n / 200.0;
    double expected;
    if (t < Tj1) {
      expected = q0 + v0 * t + j * t * t * t / 6.0;
    } else if (t < Ta - Tj1) {
      expected = q0 + v0 * t + alima / 6.0 * (3 * t * t - 3 * Tj1 * t + Tj1 * Tj1);
    } else if (t < Ta) {
      expected = q0 + (vlim + v0) * Ta / 2.0 - vlim * (Ta - t) + j * std::pow(Ta - t, 3) / 6.0;
    } else if (t < Ta + p.Tv) {
      expected = q0 + (vlim + v0) * Ta / 2.0 + vlim * (t - Ta);
    } else if (t < T - Td + Tj2) {
      const double s = t - T + Td;
      expected = q1 - (vlim + v1) * Td / 2.0 + vlim * s - j * s * s * s / 6.0;
    } else if (t < T - Tj2) {
      const double s = t - T + Td;
      // Erratum 3 writes +alimd/6 (...) with alimd the (negative) deceleration: -|alimd| here.
      expected = q1 - (vlim + v1) * Td / 2.0 + vlim * s - alimd / 6.0 * (3 * s * s - 3 * Tj2 * s + Tj2 * Tj2);
    } else {
      expected = q1 - v1 * (T - t) - j * std::pow(T - t, 3) / 6.0;
    }
    INFO("t = " << t);
    CHECK_THAT(traj.value(t)[0], WithinAbs(expected, 1e-12));
  }
}

TEST_CASE("double-S: negative displacement mirrors the positive one", "[double-s]") {
  const DoubleSProfile up = plan_double_s({.q0 = 0, .q1 = 10, .v0 = 1, .v1 = 0, .vmax = 5, .amax = 10, .jmax = 30});
  const DoubleSProfile down = plan_double_s({.q0 = 0, .q1 = -10, .v0 = -1, .v1 = 0, .vmax = 5, .amax = 10, .jmax = 30});
  CHECK_THAT(down.duration(), WithinRel(up.duration(), 1e-15));
  CHECK_THAT(down.vlim, WithinRel(-up.vlim, 1e-15));
  CHECK_THAT(double_s(down).value(1.0)[0], WithinRel(-double_s(up).value(1.0)[0], 1e-14));
}

TEST_CASE("double-S: inputs with no solution name the violated condition", "[double-s]") {
  // From v0 = 10 to rest within 1: the displacement needed is 0.5 (10 + 0) (1 + 1) = 10... far more than 1.
  CHECK_THROWS_WITH(plan_double_s({.q0 = 0, .q1 = 1, .v0 = 10, .v1 = 0, .vmax = 10, .amax = 10, .jmax = 10}),
                    Contains("B&M (3.17)"));
  CHECK_THROWS_WITH(plan_double_s({.q0 = 0, .q1 = 1, .v0 = 11, .v1 = 0, .vmax = 10, .amax = 10, .jmax = 10}),
                    Contains("initial velocity 11 exceeds the velocity limit 10"));
  CHECK_THROWS_WITH(plan_double_s({.q0 = 0, .q1 = 1, .v0 = -1, .v1 = 0, .vmax = 10, .amax = 10, .jmax = 10}),
                    Contains("along the displacement"));
  CHECK_THROWS_WITH(plan_double_s({.q0 = 0, .q1 = 1, .v0 = 0, .v1 = 0, .vmax = 10, .amax = 10, .jmax = -3}),
                    Contains("jerk limit -3 of joint 1 must be positive"));
}

TEST_CASE("double-S rest to rest on 1,000 random cases is the closed-form minimum time", "[double-s][random]") {
  std::mt19937 rng(505);
  std::uniform_real_distribution<double> q(-10.0, 10.0), lim(0.0, 1.0);
  int cases[3] = {0, 0, 0};  // cruise, amax but not vmax, neither
  for (int trial = 0; trial < 1000; ++trial) {
    // Log-uniform limits over three decades, so every case of the book's algorithm is drawn.
    const double vmax = std::pow(10.0, 2 * lim(rng) - 1), amax = std::pow(10.0, 3 * lim(rng) - 1),
                 jmax = std::pow(10.0, 3 * lim(rng));
    const DoubleSInput in{.q0 = q(rng), .q1 = q(rng), .vmax = vmax, .amax = amax, .jmax = jmax};
    INFO("trial " << trial << ": q0 = " << in.q0 << ", q1 = " << in.q1 << ", vmax = " << vmax << ", amax = " << amax
                  << ", jmax = " << jmax);
    const DoubleSProfile plan = plan_double_s(in);
    ++cases[plan.Tv > 0 ? 0 : (plan.Ta > 2 * plan.Tj1 * (1 + 1e-12) ? 1 : 2)];
    CHECK_THAT(plan.duration(),
               WithinRel(minimum_rest_to_rest_time(std::abs(in.q1 - in.q0), vmax, amax, jmax), 1e-12));
    check_profile(in, 1e-10);
  }
  INFO("cruise " << cases[0] << ", amax only " << cases[1] << ", jerk only " << cases[2]);
  CHECK(cases[0] > 50);
  CHECK(cases[1] > 50);
  CHECK(cases[2] > 50);
}

TEST_CASE("double-S with boundary velocities on 1,000 random feasible cases", "[double-s][random]") {
  std::mt19937 rng(606);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int feasible = 0, no_acceleration_phase = 0, no_deceleration_phase = 0;
  while (feasible < 1000) {
    const double vmax = 1 + 9 * u(rng), amax = 1 + 19 * u(rng), jmax = 5 + 95 * u(rng);
    const double sign = u(rng) < 0.5 ? -1.0 : 1.0;
    const DoubleSInput in{.q0 = 1.0, .q1 = 1.0 + sign * 10 * u(rng), .v0 = sign * vmax * u(rng),
                          .v1 = sign * vmax * u(rng) * (u(rng) < 0.3 ? 0.0 : 1.0), .vmax = vmax, .amax = amax,
                          .jmax = jmax};
    DoubleSProfile plan;
    try {
      plan = plan_double_s(in);
    } catch (const InvalidInput&) {
      continue;  // too short to change velocity: the documented (3.17) refusal
    }
    ++feasible;
    no_acceleration_phase += plan.Ta == 0.0;
    no_deceleration_phase += plan.Td == 0.0;
    INFO("q1 = " << in.q1 << ", v0 = " << in.v0 << ", v1 = " << in.v1 << ", vmax = " << vmax << ", amax = " << amax
                 << ", jmax = " << jmax);
    check_profile(in, 1e-10);
  }
  CHECK(no_acceleration_phase > 0);
  CHECK(no_deceleration_phase > 0);
}
