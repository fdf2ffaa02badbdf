#include "trajan/optimise/jerk_limited_move.h"

#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "trajan/core/segment_builder.h"
#include "trajan/profiles/double_s.h"

namespace trajan::optimise {
namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// The move as a one-joint trajectory from q = 0, for checks at exact extrema.
PiecewisePolynomial trajectory_of(const Move& move, const MotionState& from) {
  SegmentBuilder b(0.0);
  double q = 0.0, v = from.velocity, a = from.acceleration;
  for (const ConstantJerkPhase<double>& p : move.phases) {
    const double d = p.duration;
    if (d > 0.0) b.add_constant_jerk(d, q, v, a, p.jerk);
    advance(q, v, a, d, p.jerk);
  }
  return b.build();
}

// Empty when the move reaches (h, to) from (0, from) within the bounds; else what is wrong.
std::string check_move(const Move& move, double h, const MotionState& from, const MotionState& to,
                       const JointBounds& b) {
  std::ostringstream m;
  for (const ConstantJerkPhase<double>& p : move.phases) {
    if (p.duration < -1e-12) m << "negative phase " << p.duration << "; ";
    if (std::abs(p.jerk) > b.jerk * (1 + 1e-12)) m << "jerk " << p.jerk << "; ";
  }
  const PiecewisePolynomial t = trajectory_of(move, from);
  const double T = t.end_time();
  const double scale = std::max(1.0, std::abs(h));
  if (std::abs(t.value(T)[0] - h) > 1e-9 * scale) m << "ends at " << t.value(T)[0] << " not " << h << "; ";
  if (std::abs(t.derivative(T, 1)[0] - to.velocity) > 1e-9 * b.velocity)
    m << "end velocity " << t.derivative(T, 1)[0] << "; ";
  if (std::abs(t.derivative(T, 2)[0] - to.acceleration) > 1e-9 * b.acceleration)
    m << "end acceleration " << t.derivative(T, 2)[0] << "; ";
  if (t.peak_abs(1)[0].value > b.velocity * (1 + 1e-9)) m << "peak velocity " << t.peak_abs(1)[0].value << "; ";
  if (t.peak_abs(2)[0].value > b.acceleration * (1 + 1e-9)) m << "peak acceleration " << t.peak_abs(2)[0].value << "; ";
  return m.str();
}

TEST_CASE("jerk-limited move: Biagiotti Ex 3.9-3.13 reach the time optimum (1.7804 s and 1.7542 s for 3.11, 3.12)",
          "[optimise][move]") {
  // q0 = 0, q1 = 10, a0 = a1 = 0; reference/README.md. Where the book's algorithm is optimal (rest to rest, or
  // amax reached) the durations agree with it; Ex 3.11 and 3.12 are the ones it misses.
  struct Case {
    double v0, vmax, amax, jmax, optimum;
  };
  const Case cases[] = {{1, 5, 10, 30, 2.7100}, {1, 10, 10, 30, 2.2494}, {7, 10, 10, 30, 1.7804},
                        {7.5, 10, 10, 30, 1.7542}, {0, 10, 20, 30, 2.2013}};
  for (const Case& c : cases) {
    const JointBounds b{c.vmax, c.amax, c.jmax};
    const Move m = minimum_time_move(10.0, {c.v0, 0.0}, {0.0, 0.0}, b);
    INFO("v0 = " << c.v0 << " vmax = " << c.vmax << " amax = " << c.amax);
    CHECK_THAT(m.duration(), WithinAbs(c.optimum, 5e-5));
    CHECK(check_move(m, 10.0, {c.v0, 0.0}, {0.0, 0.0}, b).empty());
  }
}

TEST_CASE("jerk-limited move: rest to rest equals the closed-form double-S for 1,000 random cases",
          "[optimise][move]") {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(0.1, 10.0);
  for (int n = 0; n < 1000; ++n) {
    const double h = (n % 2 ? -1 : 1) * u(rng), V = u(rng), A = u(rng), J = u(rng);
    const DoubleSProfile book = plan_double_s({0.0, h, 0.0, 0.0, V, A, J});
    const Move m = minimum_time_move(h, {0, 0}, {0, 0}, {V, A, J});
    INFO("h = " << h << " V = " << V << " A = " << A << " J = " << J);
    REQUIRE_THAT(m.duration(), WithinRel(book.duration(), 1e-9));
  }
}

TEST_CASE("jerk-limited move: random boundary states, minimum and fixed time, reach the goal within every limit",
          "[optimise][move]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), positive(0.5, 5.0);
  int checked = 0;
  for (int n = 0; n < 2000; ++n) {
    const JointBounds b{positive(rng), positive(rng), positive(rng)};
    const MotionState from{0.9 * b.velocity * u(rng), 0.9 * b.acceleration * u(rng)};
    const MotionState to{0.9 * b.velocity * u(rng), 0.9 * b.acceleration * u(rng)};
    // States whose acceleration forces the velocity past the limit are not reachable at all (checked upstream).
    if (std::abs(velocity_overshoot(from, b.jerk)) > b.velocity) continue;
    if (std::abs(velocity_overshoot(MotionState{to.velocity, -to.acceleration}, b.jerk)) > b.velocity) continue;
    const double h = 5.0 * u(rng);
    INFO("h = " << h << " from (" << from.velocity << ", " << from.acceleration << ") to (" << to.velocity << ", "
                << to.acceleration << ") V A J = " << b.velocity << " " << b.acceleration << " " << b.jerk);
    const Move fastest = minimum_time_move(h, from, to, b);
    REQUIRE(check_move(fastest, h, from, to, b) == "");
    const double slower = fastest.duration() * (1.0 + 0.5 * (u(rng) + 1.0));
    if (const std::optional<Move> m = fixed_time_move(h, from, to, b, slower)) {
      REQUIRE_THAT(m->duration(), WithinRel(slower, 1e-9));
      REQUIRE(check_move(*m, h, from, to, b) == "");
      ++checked;
    }
  }
  CHECK(checked > 1000);
}

}  // namespace
}  // namespace trajan::optimise
