#include "trajan/profiles/jerk_limited_motion.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <nlopt.hpp>
#include <optional>
#include <random>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/profiles/cruise_motion.h"
#include "trajan/profiles/double_s.h"
#include "trajan/profiles/synchronised_motion.h"

namespace trajan {
namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The number of random cases: the CI size unless TRAJAN_RANDOM_SCALE asks for more (10 gives the full 1,000,000).
int random_cases(int ci_size) {
  const char* scale = std::getenv("TRAJAN_RANDOM_SCALE");
  return scale ? ci_size * std::max(1, std::atoi(scale)) : ci_size;
}

std::string describe(const MotionState& from, const MotionState& to, const MotionLimits& l) {
  std::ostringstream m;
  m.precision(17);
  m << "from (" << from.position << ", " << from.velocity << ", " << from.acceleration << ") to (" << to.position
    << ", " << to.velocity << ", " << to.acceleration << ") under V " << l.velocity << " A " << l.acceleration
    << " J " << l.jerk;
  return m.str();
}

// Empty when the motion ends at `to` (within 1e-8, relative to the scale of each quantity and the distance
// travelled) and keeps every limit at the exact extrema of each phase after `from` (the braked part may lie beyond
// them): |a| at the phase ends, |v| there and where a ramp's acceleration crosses zero. Read off the phases, not off
// motion_polynomial, whose absolute breaks cannot resolve a 5e-5 s ramp after 1e8 s (its own test is below).
std::string check_motion(const JointMotion& m, const MotionState& to, const MotionLimits& l) {
  std::ostringstream out;
  const MotionState e = m.end();
  const PositionExtrema range = m.position_extrema();  // a motion's rounding grows with how far it travels
  if (std::abs(e.position - to.position) > 1e-8 * std::max({1.0, std::abs(to.position), range.max - range.min}))
    out << "ends at " << e.position << "; ";
  if (std::abs(e.velocity - to.velocity) > 1e-8 * std::max(1.0, l.velocity)) out << "end velocity " << e.velocity << "; ";
  if (std::isfinite(l.jerk) && std::abs(e.acceleration - to.acceleration) > 1e-8 * std::max(1.0, l.acceleration))
    out << "end acceleration " << e.acceleration << "; ";
  double t = 0.0, v = 0.0, a = 0.0, j = 0.0;
  for (const MotionPhase& p : m.phases()) {
    const bool braking = t < m.brake_duration() - 1e-15;
    t += p.duration;
    if (braking) continue;
    const MotionState end = advanced(p.start, p.duration, p.jerk);
    v = std::max({v, std::abs(p.start.velocity), std::abs(end.velocity)});
    a = std::max({a, std::abs(p.start.acceleration), std::abs(end.acceleration)});
    j = std::max(j, std::abs(p.jerk));
    const double zero = p.jerk != 0.0 ? -p.start.acceleration / p.jerk : -1.0;
    if (zero > 0.0 && zero < p.duration) v = std::max(v, std::abs(advanced(p.start, zero, p.jerk).velocity));
  }
  if (v > l.velocity * (1 + 1e-9)) out << "peak velocity " << v << "; ";
  if (std::isfinite(l.jerk) && a > l.acceleration * (1 + 1e-9)) out << "peak acceleration " << a << "; ";
  if (j > l.jerk * (1 + 1e-9)) out << "peak jerk " << j << "; ";
  return out.str();
}

// A random case whose start needs no braking and whose goal is reachable within the limits.
struct Case {
  MotionState from, to;
  MotionLimits limits;
};

Case random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 4.0);
  for (;;) {
    Case c;
    c.limits = {pos(rng), pos(rng) * 2.0, pos(rng) * 10.0};
    const double V = c.limits.velocity, A = c.limits.acceleration, J = c.limits.jerk;
    c.from = {2.0 * u(rng), V * u(rng), A * u(rng)};
    c.to = {2.0 * u(rng), V * u(rng), A * u(rng)};
    // a fifth of the cases start or end at rest, zero displacement, or at the velocity limit
    switch (rng() % 10) {
      case 0: c.from.velocity = c.from.acceleration = 0.0; break;
      case 1: c.to.velocity = c.to.acceleration = 0.0; break;
      case 2: c.to.position = c.from.position; break;
      case 3: c.from.velocity = V, c.from.acceleration = 0.0; break;
      default: break;
    }
    const double w0 = c.from.velocity + c.from.acceleration * std::abs(c.from.acceleration) / (2.0 * J);
    const double w1 = c.to.velocity - c.to.acceleration * std::abs(c.to.acceleration) / (2.0 * J);
    if (std::abs(w0) <= V && std::abs(w1) <= V) return c;
  }
}

// Random cases for several joints.
struct Joints {
  std::vector<MotionState> from, to;
  std::vector<MotionLimits> limits;
};

Joints random_joints(std::mt19937& rng, int n) {
  Joints j;
  for (int i = 0; i < n; ++i) {
    const Case c = random_case(rng);
    j.from.push_back(c.from), j.to.push_back(c.to), j.limits.push_back(c.limits);
  }
  return j;
}

// Empty when the case's optimum m reaches the goal within the limits and the time-reversed problem
// (q1, -v1, a1) -> (q0, -v0, a0), which other families solve (ACC0 <-> ACC1), has the same duration.
std::string check_optimum(const JointMotion& m, const Case& c) {
  const std::string failure = check_motion(m, c.to, c.limits);
  if (!failure.empty()) return failure;
  const MotionState rf{c.to.position, -c.to.velocity, c.to.acceleration};
  const MotionState rt{c.from.position, -c.from.velocity, c.from.acceleration};
  const double reversed = time_optimal_motion(rf, rt, c.limits).duration();
  if (std::abs(reversed - m.duration()) <= 1e-9 * std::max(1.0, m.duration())) return {};
  std::ostringstream out;
  out.precision(12);
  out << m.duration() << " s, reversed " << reversed << " s";
  return out.str();
}

// ---------------------------------------------------------------------------------------------------------------
// The independent check: a generic optimiser (NLopt SLSQP, several random starts) over the durations of the seven
// phases of each jerk pattern (j, 0, -j, 0, +-j, 0, -+j), j = +-J, in which the zero-jerk phases may hold any
// acceleration, not only the limits. It knows nothing of the families or their algebra; whatever it finds and passes
// an exact check is an upper bound on the optimum.
struct BruteForce {
  MotionState from, to;
  MotionLimits l;
  std::array<double, 7> jerk{};

  MotionState end_of(const double* t) const {
    JointMotion m(from);
    for (int k = 0; k < 7; ++k) m.append(std::max(t[k], 0.0), jerk[k]);
    return m.end();
  }
  // Velocity at the ends and at four points inside each phase (the optimiser's smooth stand-in for the extrema).
  std::array<double, 36> velocities(const double* t) const {
    std::array<double, 36> v{};
    MotionState s = from;
    int n = 0;
    for (int k = 0; k < 7; ++k) {
      const double d = std::max(t[k], 0.0);
      for (int q = 1; q <= 5; ++q) {
        const double tau = d * q / 5.0;
        v[n++] = s.velocity + tau * (s.acceleration + tau * jerk[k] / 2.0);
      }
      JointMotion step(s);
      step.append(d, jerk[k]);
      s = step.end();
    }
    v[35] = from.velocity;
    return v;
  }
};

// f(x, r) and, when g is given, its forward-difference Jacobian (m rows, 7 columns, row-major as NLopt wants it).
template <typename F>
void with_gradient(unsigned m, double* r, const double* x, double* g, F f) {
  f(x, r);
  if (!g) return;
  std::array<double, 7> y;
  std::copy(x, x + 7, y.begin());
  std::vector<double> r2(m);
  for (int k = 0; k < 7; ++k) {
    const double h = 1e-7 * std::max(1.0, x[k]);
    y[k] = x[k] + h;
    f(y.data(), r2.data());
    for (unsigned i = 0; i < m; ++i) g[i * 7 + k] = (r2[i] - r[i]) / h;
    y[k] = x[k];
  }
}

// The generic optimiser's best over the patterns, from four random starts each: without `duration`, the least
// duration that reaches the goal; with it, the least end position over the motions of exactly that duration that end
// at the goal's velocity and acceleration (the goal's position free).
double generic_optimum(const MotionState& from, const MotionState& to, const MotionLimits& l, double seed_time,
                       std::mt19937& rng, std::optional<double> duration = std::nullopt) {
  struct Problem {
    BruteForce bf;
    std::optional<double> duration;
  };
  double best = kInf;
  for (const double j : {l.jerk, -l.jerk}) {
    for (const double sigma : {-1.0, 1.0}) {
      Problem p{{from, to, l, {j, 0.0, -j, 0.0, sigma * j, 0.0, -sigma * j}}, duration};
      for (int start = 0; start < 4; ++start) {
        nlopt::opt opt(nlopt::LD_SLSQP, 7);
        opt.set_lower_bounds(std::vector<double>(7, 0.0));
        opt.set_min_objective(
            [](unsigned, const double* x, double* g, void* data) {
              const auto* d = static_cast<const Problem*>(data);
              double value = 0.0;
              if (!d->duration) {
                if (g) std::fill(g, g + 7, 1.0);
                for (int k = 0; k < 7; ++k) value += x[k];
                return value;
              }
              with_gradient(1, &value, x, g, [d](const double* y, double* out) {
                out[0] = d->bf.end_of(y).position;
              });
              return value;
            },
            &p);
        opt.add_equality_mconstraint(
            [](unsigned m, double* r, unsigned, const double* x, double* g, void* data) {
              const auto* d = static_cast<const Problem*>(data);
              with_gradient(m, r, x, g, [d](const double* y, double* out) {
                const MotionState e = d->bf.end_of(y);
                double total = 0.0;
                for (int k = 0; k < 7; ++k) total += y[k];
                out[0] = d->duration ? total - *d->duration : e.position - d->bf.to.position;
                out[1] = e.velocity - d->bf.to.velocity;
                out[2] = e.acceleration - d->bf.to.acceleration;
              });
            },
            &p, std::vector<double>(3, 1e-10));
        opt.add_inequality_mconstraint(
            [](unsigned m, double* r, unsigned, const double* x, double* g, void* data) {
              const auto* d = static_cast<const Problem*>(data);
              with_gradient(m, r, x, g, [d](const double* y, double* out) {
                const std::array<double, 36> v = d->bf.velocities(y);
                for (int i = 0; i < 36; ++i) out[i] = std::abs(v[i]) - d->bf.l.velocity;
                MotionState s = d->bf.from;
                for (int k = 0; k < 7; ++k) {
                  JointMotion step(s);
                  step.append(std::max(y[k], 0.0), d->bf.jerk[k]);
                  s = step.end();
                  out[36 + k] = std::abs(s.acceleration) - d->bf.l.acceleration;
                }
              });
            },
            &p, std::vector<double>(43, 1e-10));
        opt.set_xtol_rel(1e-12);
        opt.set_maxeval(400);
        std::uniform_real_distribution<double> u(0.0, 2.0 * seed_time / 7.0);
        std::vector<double> x(7);
        for (double& t : x) t = u(rng);
        double value = 0.0;
        try {
          opt.optimize(x, value);
        } catch (const std::exception&) {
          continue;
        }
        JointMotion m(from);
        for (int k = 0; k < 7; ++k) m.append(std::max(x[k], 0.0), p.bf.jerk[k]);
        // Only a motion that passes the exact check counts: at the goal (or, at a fixed duration, at its own end
        // position with the goal's velocity and acceleration, lasting that long).
        const MotionState goal = duration ? MotionState{m.end().position, to.velocity, to.acceleration} : to;
        if (!check_motion(m, goal, l).empty()) continue;
        if (!duration) {
          best = std::min(best, m.duration());
        } else if (std::abs(m.duration() - *duration) <= 1e-9 * std::max(1.0, *duration)) {
          best = std::min(best, m.end().position);
        }
      }
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------------------------

TEST_CASE("jerk-limited motion: B&M Ex 3.9-3.13 at the time optimum (Ex 3.11 1.7804 s, Ex 3.12 1.7542 s)",
          "[profiles][jerk]") {
  // q0 = 0, q1 = 10, v1 = 0, a0 = a1 = 0 (reference/README.md). The book's own algorithm gives 1.9384 s
  // for Ex 3.11 and 2.6667 s for Ex 3.12 (double-s-book); the others it solves optimally.
  struct Example {
    double v0, vmax, amax, jmax, optimum;
  };
  const Example examples[] = {{1, 5, 10, 30, 2.7100}, {1, 10, 10, 30, 2.2494}, {7, 10, 10, 30, 1.7804},
                              {7.5, 10, 10, 30, 1.7542}, {0, 10, 20, 30, 2.2013}};
  for (const Example& e : examples) {
    const MotionLimits l{e.vmax, e.amax, e.jmax};
    const JointMotion m = time_optimal_motion({0.0, e.v0, 0.0}, {10.0, 0.0, 0.0}, l);
    INFO("v0 " << e.v0 << " vmax " << e.vmax << " amax " << e.amax);
    CHECK_THAT(m.duration(), WithinAbs(e.optimum, 5e-5));
    CHECK(check_motion(m, {10.0, 0.0, 0.0}, l).empty());
  }
}

TEST_CASE("jerk-limited motion: issue 14's state-to-state cases at their independently computed optima",
          "[profiles][jerk]") {
  // The figures come from a fine-grid optimum written apart from trajan (6 digits given); the old min-time NLP
  // stopped at 16.834 s, 5.6055 s and 0.30560 s.
  struct Example {
    double q0, q1, v0, v1, V, A, J, optimum;
  };
  const Example examples[] = {
      {0.0910409828044, 3.83508906507, 2.43292048954, 1.9947263604, 2.74663859644, 0.475415692059, 33.1821397544,
       1.60158},
      {-1.29594162843, -0.551386098808, 1.13241681957, 1.13281043564, 2.84865416697, 18.9051478453, 1.01817475868,
       0.649675},
      {2.62332316194, 1.77667078776, -3.45025835952, -2.09072422192, 4.3853945914, 8.40947265425, 143.292541023,
       0.286900}};
  for (const Example& e : examples) {
    const MotionState from{e.q0, e.v0, 0.0}, to{e.q1, e.v1, 0.0};
    const MotionLimits l{e.V, e.A, e.J};
    const JointMotion m = time_optimal_motion(from, to, l);
    INFO(describe(from, to, l));
    CHECK_THAT(m.duration(), WithinAbs(e.optimum, 5e-6));
    CHECK(check_motion(m, to, l).empty());
  }
}

TEST_CASE("jerk-limited motion: rest to rest equals the closed-form double-S on 2,000 random cases (and so does the "
          "cruise family's fastest member)",
          "[profiles][jerk]") {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> u(0.1, 5.0);
  for (int k = 0; k < 2000; ++k) {
    const double h = (rng() % 2 ? 1.0 : -1.0) * u(rng), V = u(rng), A = u(rng), J = 10.0 * u(rng);
    const JointMotion m = time_optimal_motion({0.0, 0.0, 0.0}, {h, 0.0, 0.0}, {V, A, J});
    const DoubleSProfile d = plan_double_s({.q0 = 0.0, .q1 = h, .vmax = V, .amax = A, .jmax = J});
    INFO(describe({}, {h, 0.0, 0.0}, {V, A, J}));
    REQUIRE(std::abs(m.duration() - d.duration()) <= 1e-9 * d.duration());
    // The cruise family's fastest member too (the min-time transcription's family).
    REQUIRE(std::abs(fastest_cruise({}, {h, 0.0, 0.0}, {V, A, J}).duration() - d.duration()) <= 1e-9 * d.duration());
  }
}

TEST_CASE("jerk-limited motion: random states to random states reach the goal within the limits, symmetric in time",
          "[profiles][jerk][random]") {
  // 100,000 cases in CI; TRAJAN_RANDOM_SCALE=10 runs the full 1,000,000.
  std::mt19937 rng(20261215);
  const int n = random_cases(100000);
  for (int k = 0; k < n; ++k) {
    const Case c = random_case(rng);
    const JointMotion m = time_optimal_motion(c.from, c.to, c.limits);
    const std::string failure = check_optimum(m, c);
    if (!failure.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": " << failure);
  }
  SUCCEED(n << " cases");
}

TEST_CASE("jerk-limited motion: an infinite velocity or acceleration limit, on random cases", "[profiles][jerk][random]") {
  // The fuzzer found a problem with no acceleration limit whose motion missed its goal (the verification's scales
  // came from the infinite limit); every limit left out, one at a time.
  std::mt19937 rng(20261220);
  const int n = random_cases(5000);
  for (int k = 0; k < n; ++k) {
    Case c = random_case(rng);
    (k % 2 ? c.limits.velocity : c.limits.acceleration) = kInf;
    const JointMotion m = time_optimal_motion(c.from, c.to, c.limits);
    const std::string failure = check_optimum(m, c);
    if (!failure.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": " << failure);
    const double T = plan_joint_motion(c.from, c.to, c.limits).blocked.next_feasible(1.5 * m.duration());
    if (const std::optional<JointMotion> slower = motion_of_duration(c.from, c.to, c.limits, T)) {
      const std::string f = check_motion(*slower, c.to, c.limits);
      if (!f.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << " in " << T << " s: " << f);
    }
  }
}

TEST_CASE("jerk-limited motion: never slower than an independent generic optimiser over seven-phase patterns",
          "[profiles][jerk][random]") {
  std::mt19937 rng(20261216);
  const int n = random_cases(300);
  int matched = 0;
  for (int k = 0; k < n; ++k) {
    const Case c = random_case(rng);
    const double ours = time_optimal_motion(c.from, c.to, c.limits).duration();
    const double brute = generic_optimum(c.from, c.to, c.limits, ours, rng);
    if (brute < ours * (1.0 - 1e-7)) {
      FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": " << ours << " s, the generic optimiser "
                   << brute << " s");
    }
    if (brute <= ours * (1.0 + 1e-6)) ++matched;
  }
  // The check has teeth only if the generic optimiser usually finds the optimum itself.
  INFO(matched << " of " << n << " matched");
  CHECK(matched >= n / 2);
}

TEST_CASE("jerk-limited motion: a quartic root off by its rounded coefficients is refined, not lost",
          "[profiles][jerk]") {
  // From the 100,000-case synchronisation suite (TRAJAN_RANDOM_SCALE=10): the only valid family's root missed the
  // end position by 5.1e-9 against a tolerance of 3.2e-9, and the solver found no profile. The same problem rounded
  // to 12 digits passes without the refinement: the two durations agree.
  const MotionState from{1.8140665282986284, -2.2993118063583267, -0.44990491456458703};
  const MotionState to{-1.0039917214034557, 0.25041078482613133, 2.5986992050812705};
  const MotionLimits limits{3.5320234560003207, 6.3697805886111247, 2.1121984782088128};
  const JointMotion m = time_optimal_motion(from, to, limits);
  CHECK(check_motion(m, to, limits).empty());
  const JointMotion rounded = time_optimal_motion({1.8140665283, -2.29931180636, -0.449904914565},
                                                  {-1.0039917214, 0.250410784826, 2.59869920508},
                                                  {3.532023456, 6.36978058861, 2.11219847821});
  CHECK_THAT(m.duration(), WithinAbs(rounded.duration(), 1e-8));
}

TEST_CASE("jerk-limited motion: a short motion is held to its own scale, not to the changes of velocity it needs none "
          "of", "[profiles][jerk]") {
  // Found by a random search with both boundary velocities on the limit (not in the suites' generators). The end
  // position's tolerance was the problem's, 1e-9 of V times the time to change velocity (V / A = 986 s here): a
  // candidate of no length passed as reaching a goal 1.4e-4 ahead, where a cruise at V for 3.4e-7 s reaches it.
  const MotionLimits l{425.61903513594501, 0.43163632792409923, 0.02519338577632509};
  const MotionState from{9024.7066984598732, l.velocity, 0.0}, to{9024.7068433254663, l.velocity, 0.0};
  const JointMotion cruise = time_optimal_motion(from, to, l);
  CHECK(check_motion(cruise, to, l).empty());
  CHECK_THAT(cruise.duration(), WithinRel((to.position - from.position) / l.velocity, 1e-9));
  // Under an infinite jerk limit (the trapezoid family's own check): a goal 1.05e-6 behind a joint moving at
  // 93 rad/s must be reached by braking, reversing and coming back (25,438 s under A = 0.0147), not in no time.
  const MotionLimits trapezoid{kInf, 0.01469315305746375, kInf};
  const MotionState ahead{-6.1575376429860589e-06, 93.441402606330044, 0.0};
  const MotionState behind{-7.2080492028846622e-06, 93.441402606330044, 0.0};
  const JointMotion reversal = time_optimal_motion(ahead, behind, trapezoid);
  CHECK(check_motion(reversal, behind, trapezoid).empty());
  CHECK(reversal.duration() > 2.0 * ahead.velocity / trapezoid.acceleration);
}

TEST_CASE("jerk-limited motion: a one-limit root on the end of its range, within rounding, is not lost",
          "[profiles][jerk]") {
  // A reversal at zero displacement (found by the same search): the optimum holds +A from -173 to 173 rad/s,
  // T = 2 v / A + A / J, the one-limit family's middle ramp exactly the ramp to a1 = 0. Its quartic root came out
  // 5.8e-13 s short, the last ramp negative, the end acceleration 5.3e-11 off where 3.2e-12 is allowed: no profile
  // was found (an internal error). The candidate is now also tried on the ramp's end.
  const MotionLimits l{200.0, 0.0031731276795877437, 91.31934575929867};
  const double v = 173.20593017333778, q = 0.0042646795006592419;
  for (const double sign : {1.0, -1.0}) {
    const MotionState from{q, -sign * v, 0.0}, to{q, sign * v, 0.0};
    const JointMotion m = time_optimal_motion(from, to, l);
    CHECK(check_motion(m, to, l).empty());
    CHECK_THAT(m.duration(), WithinRel(2.0 * v / l.acceleration + l.acceleration / l.jerk, 1e-12));
  }
}

TEST_CASE("jerk-limited motion: the acceleration limit held to the end from just below it is found",
          "[profiles][jerk][random]") {
  // Found by the min-time search's random problems: from a0 = A - 6.2e-7 to af = A, a ramp of 5e-10 s and the limit
  // held to the end. The one-limit family's quartic has a double root there, which the rounding of its constant
  // term (1.5e-21 where 0 is exact) turned into a complex pair: no profile found (an internal error).
  const MotionLimits found{12.272440977984772, 2.3372540285483816, 1193.8565011922444};
  const MotionState from{-8.8195640654461283, -1.0227256807761302, 2.3372534114990415},
      to{-2.4096477680419413, 5.5685880791858482, 2.3372540285483816};
  const JointMotion m = time_optimal_motion(from, to, found);
  CHECK(check_motion(m, to, found).empty());
  CHECK_THAT(m.duration(), WithinRel(2.8201101290028374, 1e-12));
  // The class: +-A held throughout but for a ramp of 1e-12 to 1e-6 of A at the start or the end. That motion is
  // feasible, so the optimum is no longer; reversed in time, held from the start.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  const int cases = random_cases(2000);
  for (int k = 0; k < cases; ++k) {
    // J >= 20 A^2 / V: the ramps between 0 and +-A change the velocity by at most V / 40, so both ends can be held.
    const double V = std::pow(10.0, 2.0 * u(rng)) * 10.0, A = std::pow(10.0, 2.0 * u(rng));
    const MotionLimits l{V, A, 20.0 * A * A / V * std::pow(10.0, 3.0 * unit(rng))};
    const double sign = u(rng) < 0.0 ? -1.0 : 1.0, held = sign * l.acceleration;
    const double gap = std::pow(10.0, -6.0 - 6.0 * unit(rng)) * l.acceleration, ramp = gap / l.jerk;
    // The velocity stays within the limits while held: it runs from v to v + A t.
    const double hold = unit(rng) * 1.7 * l.velocity / l.acceleration;
    const double v = sign * (-0.9 * l.velocity + 0.1 * l.velocity * unit(rng));
    const bool ramp_first = u(rng) < 0.0;
    JointMotion constructed(MotionState{3.0 * u(rng), v, ramp_first ? held - sign * gap : held});
    if (ramp_first) constructed.append(ramp, sign * l.jerk);
    constructed.append(hold, 0.0);
    if (!ramp_first) constructed.append(ramp, -sign * l.jerk);
    const MotionState start = constructed.start(), goal = constructed.end();
    INFO(describe(start, goal, l) << " (held " << hold << " s, ramp " << ramp << " s "
                                  << (ramp_first ? "first" : "last") << ")");
    const JointMotion optimum = time_optimal_motion(start, goal, l);
    CHECK(check_motion(optimum, goal, l).empty());
    CHECK(optimum.duration() <= constructed.duration() * (1.0 + 1e-9) + 1e-12);
  }
}

TEST_CASE("jerk-limited motion: equal boundary velocities, a goal just behind: the reversal is found",
          "[profiles][jerk]") {
  // A joint moving at -169.5 rad/s must end 0.0042 rad behind at the same speed: three ramps (+J, -J, +J) of
  // t / 2, t, t / 2 with J t^3 / 4 + 2 v t = h. The quartic lost that root (its resolvent's double root, above) and
  // the solver found no profile; before the position tolerance was held to the motion's own travel it returned
  // a motion of no length instead.
  const MotionLimits l{kInf, 167.78424172939634, 0.0013856876845360162};
  const MotionState from{1731.1927349334301, -169.50367441243048, 0.0}, to{1731.19698218, from.velocity, 0.0};
  const JointMotion m = time_optimal_motion(from, to, l);
  CHECK(check_motion(m, to, l).empty());
  const double h = to.position - from.position, v = from.velocity, J = l.jerk;
  double t = std::sqrt(-8.0 * v / J);  // Newton on J t^3 / 4 + 2 v t - h from the root at h = 0
  for (int i = 0; i < 4; ++i) t -= (J * t * t * t / 4.0 + 2.0 * v * t - h) / (3.0 * J * t * t / 4.0 + 2.0 * v);
  CHECK_THAT(m.duration(), WithinRel(2.0 * t, 1e-9));
  // Zero displacement at rest, the boundary accelerations nearly equal (the same search): no profile was found.
  const MotionLimits slow{231.9615113998079, 0.93521342096016813, 0.013109264689023566};
  const MotionState pushed{2.6295165965350538e-06, 0.0, 0.78914290178593927};
  const MotionState back{2.6295165965350538e-06, 0.0, 0.78908681836157391};
  CHECK(check_motion(time_optimal_motion(pushed, back, slow), back, slow).empty());
}

TEST_CASE("jerk-limited motion: a start beyond the limits is braked into them first", "[profiles][jerk]") {
  const MotionLimits l{1.0, 2.0, 10.0};
  struct Start {
    MotionState state;
    const char* what;
  };
  const Start starts[] = {{{0.0, 1.5, 0.0}, "velocity beyond"},
                          {{0.0, 0.5, 3.0}, "acceleration beyond"},
                          {{0.0, 0.9, 1.5}, "acceleration carrying the velocity beyond"},
                          {{0.0, -1.4, -2.6}, "both beyond, negative"}};
  for (const Start& s : starts) {
    INFO(s.what);
    const MotionState goal{0.3, 0.0, 0.0};
    const JointMotion m = time_optimal_motion(s.state, goal, l);
    CHECK(m.brake_duration() > 0.0);
    CHECK(check_motion(m, goal, l).empty());
    const MotionState braked = m.state_at(m.brake_duration());
    CHECK(std::abs(braked.velocity) <= l.velocity * (1 + 1e-12));
    CHECK(std::abs(braked.acceleration) <= l.acceleration * (1 + 1e-12));
  }
  // Full acceleration needs a velocity range of A^2 / (2 J) each way: with A^2 > 4 J V, a state that ramps into the
  // limit cannot then be held within the velocity range.
  CHECK_THROWS_WITH(time_optimal_motion({0.0, 1.0, 3.0}, {1.0, 0.0, 0.0}, {0.1, 2.0, 1.0}),
                    Catch::Contains("cannot be braked into the limits"));
}

TEST_CASE("jerk-limited motion: boundary states on the velocity limit within rounding keep their acceleration",
          "[profiles][jerk]") {
  // Found by the via-state search (issue 14): a start at -V with an acceleration of rounding size pushing further, a
  // goal at V reached with a small deceleration (from V + 1e-12). Both overshoot V by less than a double resolves;
  // the solver threw "no profile found" until the velocity-limited family kept the boundary accelerations.
  const MotionLimits l{1.48834518717, 3.80397836759, 23.1426283785};
  const MotionState start{0.0, -1.48834518717, -5.59968331914e-09}, goal{-0.255786069242, 1.39738645841, 3.77863869466};
  const JointMotion m = time_optimal_motion(start, goal, l);
  CHECK(check_motion(m, goal, l).empty());
  CHECK_THAT(m.duration(), WithinAbs(time_optimal_motion({0.0, -1.48834518717, 0.0}, goal, l).duration(), 1e-9));
  const MotionLimits l2{2.61799387799, 6.98131700798, 52.3598775598};
  const MotionState on_limit{0.785398163397, 2.61799387799, -1.03454157e-05};
  const JointMotion arrive = time_optimal_motion({0.0, 0.0, 0.0}, on_limit, l2);
  CHECK(check_motion(arrive, on_limit, l2).empty());
  CHECK_THAT(arrive.duration(), WithinAbs(0.554166667, 1e-9));
}

TEST_CASE("jerk-limited motion: bad input is named", "[profiles][jerk]") {
  CHECK_THROWS_WITH(time_optimal_motion({}, {1.0, 2.0, 0.0}, {1.0, 1.0, 1.0}),
                    Catch::Contains("goal velocity 2 exceeds the velocity limit 1"));
  CHECK_THROWS_WITH(time_optimal_motion({}, {1.0, 0.0, 3.0}, {1.0, 1.0, 1.0}),
                    Catch::Contains("goal acceleration 3 exceeds the acceleration limit 1"));
  CHECK_THROWS_WITH(time_optimal_motion({}, {1.0, 0.9, -0.9}, {1.0, 1.0, 1.0}),
                    Catch::Contains("beyond the velocity limit"));
  CHECK_THROWS_WITH(time_optimal_motion({}, {1.0, 0.0, 0.0}, {1.0, -1.0, 1.0}),
                    Catch::Contains("acceleration limit -1 must be positive"));
  CHECK_THROWS_WITH(time_optimal_motion({std::nan(""), 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 1.0}),
                    Catch::Contains("start position nan is not finite"));
  CHECK_THROWS_WITH(synchronise_motions({{}, {}}, {{1.0, 0.0, 0.0}, {1.0, 5.0, 0.0}}, {{1, 1, 1}, {1, 1, 1}}),
                    Catch::Contains("joint 2: goal velocity 5"));
}

TEST_CASE("jerk-limited motion: an infinite jerk limit gives the time-optimal trapezoid", "[profiles][jerk]") {
  const MotionLimits l{2.0, 4.0, kInf};
  // Rest to rest reaching V: T = h / V + V / A.
  CHECK_THAT(time_optimal_motion({}, {5.0, 0.0, 0.0}, l).duration(), WithinAbs(5.0 / 2.0 + 2.0 / 4.0, 1e-12));
  // Short: a triangle, T = 2 sqrt(h / A).
  CHECK_THAT(time_optimal_motion({}, {0.25, 0.0, 0.0}, l).duration(), WithinAbs(2.0 * std::sqrt(0.25 / 4.0), 1e-12));
  // Boundary velocity against the motion: brake, reverse.
  const JointMotion m = time_optimal_motion({0.0, -1.0, 0.0}, {1.0, 1.0, 0.0}, l);
  CHECK(check_motion(m, {1.0, 1.0, 0.0}, l).empty());
  // The jerk-limited optimum approaches it as J grows.
  const double large_j = time_optimal_motion({0.0, -1.0, 0.0}, {1.0, 1.0, 0.0}, {2.0, 4.0, 1e7}).duration();
  CHECK_THAT(large_j, WithinAbs(m.duration(), 1e-5));
}

TEST_CASE("jerk-limited motion: position extrema and the first passage of a position", "[profiles][jerk]") {
  // Moving away at 0.9 V to a goal behind: overshoot, reverse, arrive at rest.
  const MotionLimits l{1.0, 2.0, 8.0};
  const JointMotion m = time_optimal_motion({0.0, 0.9, 0.0}, {-0.5, 0.0, 0.0}, l);
  const PositionExtrema e = m.position_extrema();
  double max = -kInf, max_t = 0.0, min = kInf, min_t = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    const double t = m.duration() * k / 200000.0, q = m.state_at(t).position;
    if (q > max) max = q, max_t = t;
    if (q < min) min = q, min_t = t;
  }
  CHECK_THAT(e.max, WithinAbs(max, 1e-9));
  CHECK_THAT(e.max_time, WithinAbs(max_t, 1e-4));
  CHECK_THAT(e.min, WithinAbs(-0.5, 1e-12));
  CHECK_THAT(e.min_time, WithinAbs(m.duration(), 1e-6));  // v -> 0 at the end: a flat minimum
  CHECK(e.max > 0.0);
  // q = 0 is passed at the start, then again on the way back.
  CHECK(*m.first_time_at(0.0) == 0.0);
  const double back = *m.first_time_at(-0.25);
  CHECK_THAT(m.state_at(back).position, WithinAbs(-0.25, 1e-12));
  CHECK(m.state_at(back).velocity < 0.0);
  CHECK(!m.first_time_at(5.0).has_value());
  (void)min_t;
}

TEST_CASE("jerk-limited motion: durations from the optimum on, except the blocked intervals", "[profiles][jerk]") {
  // Cruising at V towards a goal at the start, to arrive cruising at V: the optimum is the cruise itself. A little
  // longer is a shallow dip of the velocity, which can lose only so much distance in so short a time (0.004 here);
  // beyond that the joint must slow down further, which takes a good deal longer: a blocked interval.
  const MotionLimits l{1.0, 1.0, 1.0};
  const MotionState from{0.0, 1.0, 0.0}, to{0.5, 1.0, 0.0};
  const JointTiming timing = plan_joint_motion(from, to, l);
  CHECK_THAT(timing.fastest.duration(), WithinAbs(0.5, 1e-12));
  REQUIRE(timing.blocked.count >= 1);
  const auto [lower, upper] = timing.blocked.interval[0];
  CHECK(lower > 0.5);
  CHECK(lower < 0.51);
  CHECK(motion_of_duration(from, to, l, 0.5 + 0.5 * (lower - 0.5)).has_value());
  CHECK(!motion_of_duration(from, to, l, 0.5 * (lower + upper)).has_value());
  for (const double T : {upper, upper * 1.01, upper * 2.0, upper * 10.0}) {
    const std::optional<JointMotion> m = motion_of_duration(from, to, l, T);
    REQUIRE(m.has_value());
    CHECK_THAT(m->duration(), WithinAbs(T, 1e-9 * T));
    CHECK(check_motion(*m, to, l).empty());
  }
}

TEST_CASE("jerk-limited motion: a duration within rounding of a blocked interval's end is that end", "[profiles][jerk]") {
  // The dip of the case above: its deepest dip ends a blocked interval's start. A common duration a rounding error
  // above it is that dip (motion_of_duration takes it), so synchronisation must not move it to the interval's end.
  const MotionLimits l{1.0, 1.0, 1.0};
  const MotionState from{0.0, 1.0, 0.0}, to{0.5, 1.0, 0.0};
  const JointTiming timing = plan_joint_motion(from, to, l);
  REQUIRE(timing.blocked.count >= 1);
  const auto [lower, upper] = timing.blocked.interval[0];
  const double rounding = 1e-9 * std::max(1.0, upper);  // of the upper end; the lower is below 1 s
  for (const double T : {lower + 4e-10, upper - 0.4 * rounding}) {
    INFO("T " << T << " s, the interval (" << lower << ", " << upper << ") s");
    CHECK_FALSE(timing.blocked.blocks(T));
    CHECK(timing.blocked.next_feasible(T) == T);
    const std::optional<JointMotion> m = motion_of_duration(from, to, l, T);
    REQUIRE(m.has_value());
    CHECK_THAT(m->duration(), WithinAbs(T, 1e-9 * std::max(1.0, T)));  // the end's own motion
    CHECK(check_motion(*m, to, l).empty());
  }
  for (const double T : {lower + 2e-9, 0.5 * (lower + upper), upper - 2.0 * rounding}) {
    INFO("T " << T << " s");
    CHECK(timing.blocked.blocks(T));
    CHECK(timing.blocked.next_feasible(T) == upper);
    CHECK_FALSE(motion_of_duration(from, to, l, T).has_value());
  }
  // Synchronised with a joint whose own optimum is that duration, the common duration stays there.
  const MotionLimits other{1.0, 1.0, 1.0};
  const double slower = lower + 4e-10;
  const SynchronisedMotion s = synchronise_motions({from, {}}, {to, {0.0, 0.0, 0.0}}, {l, other},
                                                   {Synchronisation::time, slower});
  CHECK_THAT(s.duration, WithinAbs(slower, 1e-9));
}

TEST_CASE("jerk-limited motion: a blocked interval from just above a short optimum is kept, and synchronisation "
          "skips it", "[profiles][jerk]") {
  // Cruising at V to a goal 5.2 mm ahead at the same speed: the cruise takes 1.5689053 ms, the shallowest dip below V
  // 2.9e-10 s longer, and then nothing until the reversal at 10.04 s. Merged by an absolute 1e-9 s, the dip lost the
  // interval, and synchronisation took 1 s as feasible for this joint until its fixed-duration search failed.
  const MotionLimits l{3.3000797385243326, 1.3610571237845694, 7.9220409434577643};
  const MotionState from{1.5123596995160478, l.velocity, 0.0}, to{1.5175372120727229, l.velocity, 0.0};
  const JointTiming timing = plan_joint_motion(from, to, l);
  REQUIRE(timing.blocked.count == 1);
  CHECK_THAT(timing.blocked.interval[0][0], WithinRel(timing.fastest.duration(), 1e-6));
  CHECK(timing.blocked.interval[0][1] > 10.0);
  CHECK_FALSE(motion_of_duration(from, to, l, 0.05).has_value());
  // With a joint whose own optimum is about 1 s, the common duration is the end of the blocked interval.
  const SynchronisedMotion s = synchronise_motions({from, {}}, {to, {1.0, 0.0, 0.0}}, {l, {2.0, 4.0, 20.0}});
  CHECK(s.smallest);
  CHECK_THAT(s.duration, WithinRel(timing.blocked.interval[0][1], 1e-9));
  CHECK(check_motion(s.joints[0], to, l).empty());
}

TEST_CASE("jerk-limited motion: an optimum with one other solution is an isolated duration, blocked up to the other",
          "[profiles][jerk]") {
  // From the min-time search (the bound test's problem 10, 2 joints, 3 via points): v 1.774 -> 1.803 rad/s over
  // 0.128 rad is one fastest change of velocity (72 ms), which covers exactly that. A longer motion must dip below
  // 1.774 rad/s to cover no more, which only 2.15 s allow: the two solutions bound the blocked interval, which the
  // plan had taken for feasible (every fixed-duration search then missed it). Independent check: over the generic
  // optimiser's seven-phase patterns, the least end position a motion of such a duration reaches lies beyond the goal.
  const MotionLimits l{2.2878745450290032, 3.8128745060487983, 22.607305201505412};
  const MotionState from{-1.7760988981102743, 1.7741107235804083, 1.0758061108617767e-10};
  const MotionState to{-1.6477765562616753, 1.8032004669534358, 3.4223243128295167e-09};
  const JointTiming timing = plan_joint_motion(from, to, l);
  REQUIRE(timing.solution_count == 2);
  REQUIRE(timing.blocked.count == 1);
  const auto [lower, upper] = timing.blocked.interval[0];
  CHECK(lower == timing.fastest.duration());
  CHECK_THAT(upper, WithinRel(timing.solutions[1], 1e-15));
  CHECK(upper > 2.0);
  std::mt19937 rng(20261224);
  for (const double T : {1.001 * lower, 1.1 * lower, 0.5 * (lower + upper)}) {
    const double least = generic_optimum(from, to, l, T, rng, T);
    INFO("T " << T << " s: least end position " << least << ", goal " << to.position);
    CHECK(std::isfinite(least));  // the optimiser found motions of that duration
    CHECK(least > to.position + 1e-6);
    CHECK_FALSE(motion_of_duration(from, to, l, T).has_value());
  }
  CHECK(motion_of_duration(from, to, l, upper).has_value());
  // With a joint whose optimum lies inside the interval, synchronisation takes its end.
  const SynchronisedMotion s = synchronise_motions({{0.0, 0.0, 0.0}, from}, {{1.0, 0.0, 0.0}, to}, {{2.0, 4.0, 20.0}, l});
  CHECK(s.smallest);
  CHECK_THAT(s.duration, WithinRel(upper, 1e-9));
  CHECK(check_motion(s.joints[1], to, l).empty());
}

TEST_CASE("jerk-limited motion: a duration just above an optimum held at A up to a goal at A is taken",
          "[profiles][jerk]") {
  // From the min-time search (the bound test's problem 10): from a0 = -2.1 the optimum ramps to A, holds it and dips
  // 3.6e-4 below it for 32 us before the goal at A. 3.5e-9 s longer, a deeper dip ends 3.0e-9 beyond the goal and a
  // longer hold at a0 1.5e-9 short of it: no single family meets it, their convex combination does. Every
  // fixed-duration search missed it, and the search counted the point unreachable.
  const MotionLimits l{2.2878745450290032, 3.8128745060487983, 22.607305201505412};
  const MotionState from{-1.7760988981102743, 0.24932298980117776, -2.1356013104090046};
  const MotionState to{-1.6477765562616753, 0.85994411580908192, 3.8128745060487983};
  const JointTiming timing = plan_joint_motion(from, to, l);
  CHECK(timing.blocked.count == 0);
  for (const double T : {0.36539574113025181, timing.fastest.duration() * (1.0 + 1e-6)}) {
    const std::optional<JointMotion> m = motion_of_duration(from, to, l, T);
    REQUIRE(m.has_value());
    CHECK_THAT(m->duration(), WithinRel(T, 1e-12));
    CHECK(check_motion(*m, to, l).empty());
  }
}

TEST_CASE("jerk-limited motion: durations just above an optimum with a blocked interval are taken, by three ramps "
          "reaching beyond the goal", "[profiles][jerk]") {
  // The random suite's last misses (6 of its 7 in 50,000 had a blocked interval; 0.06-0.7 % above the optimum):
  // every cruise member of the duration ended short of the goal (beyond it in the last) and no family gave a motion
  // on the other side. The three ramps +J, -J, +J of exactly that duration do (the farthest reach where no limit
  // binds: a 300-step grid of the first with the duration fixed reaches at most 4.8e-4 beyond the goal, by that
  // structure), and the blend of the two meets the goal. Each was feasible by an independent check: grid_bound with
  // the duration fixed found trajectories within every limit at 100 and 400 steps.
  struct Miss {
    MotionState from, to;
    MotionLimits limits;
    double duration;
  };
  const Miss misses[] = {
      {{0.20093380129423766, 1.6797507859260927, -3.1421709146869983},
       {0.95807877327237545, 1.7965002930294858, 3.0001530402608023},
       {1.9403968751638783, 4.2178015564358065, 18.752326903995275},
       0.49189794359680017},
      {{0.053223564567835169, -1.8864532752958638, 0.41495994301133043},
       {-0.9945808552175901, -2.3808129330216641, -2.0118400191200649},
       {3.1521164840865348, 4.0253356255760391, 11.755880250486445},
       0.50165148229845002},
      {{-0.6685694343768529, 1.0049662205336465, -0.53843196241237223},
       {0.62340547157474635, 1.779167998076195, 1.9721978101491533},
       {2.7407817080735923, 2.4182394701742762, 5.8422792233028398},
       0.98916411087488243},
      {{-0.29228123860689825, 3.0120738461846446, 0.0},
       {0.55515937089161715, 2.202718366636776, -5.010968242122102},
       {3.0120738461846446, 5.4683335580710759, 26.052108595447194},
       0.30692751054595713},
  };
  for (const Miss& c : misses) {
    INFO(describe(c.from, c.to, c.limits) << " in " << c.duration << " s");
    const JointTiming timing = plan_joint_motion(c.from, c.to, c.limits);
    REQUIRE(timing.blocked.next_feasible(c.duration) == c.duration);
    const std::optional<JointMotion> m = motion_of_duration(c.from, c.to, c.limits, c.duration);
    REQUIRE(m.has_value());
    CHECK_THAT(m->duration(), WithinRel(c.duration, 1e-12));
    CHECK(check_motion(*m, c.to, c.limits).empty());
  }
}

TEST_CASE("synchronised motion: a slowest joint the first plan's estimate ranks lower still sets the duration",
          "[profiles][jerk]") {
  // Synchronisation plans first the joint of the largest trapezoid estimate, which ignores boundary accelerations:
  // joint 2 starts at its acceleration limit with nowhere to go (estimate 0.5 s, optimum 2.195 s), joint 1 moves
  // 1 rad from rest (estimate 1.2 s, optimum 1.220 s). Joint 2's cruise search at 1.22 s fails, and its plan raises
  // the common duration to its optimum.
  const MotionLimits l1{2.0, 4.0, 20.0}, l2{0.5, 1.0, 2.0};
  const MotionState from1{0.0, 0.0, 0.0}, to1{1.0, 0.0, 0.0}, from2{0.0, 0.0, 1.0}, to2{0.0, 0.0, 0.0};
  const double slower = time_optimal_motion(from2, to2, l2).duration();
  REQUIRE(slower > 1.5 * time_optimal_motion(from1, to1, l1).duration());
  const SynchronisedMotion s = synchronise_motions({from1, from2}, {to1, to2}, {l1, l2});
  CHECK(s.smallest);
  CHECK(s.duration == least_common_duration({plan_joint_motion(from1, to1, l1), plan_joint_motion(from2, to2, l2)}));
  CHECK_THAT(s.duration, WithinRel(slower, 1e-12));
  CHECK(check_motion(s.joints[0], to1, l1).empty());
  CHECK(check_motion(s.joints[1], to2, l2).empty());
}

TEST_CASE("jerk-limited motion: every duration outside the blocked intervals is taken exactly, on random cases",
          "[profiles][jerk][random]") {
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> stretch(0.0, 1.0);
  const int n = random_cases(5000);
  for (int k = 0; k < n; ++k) {
    const Case c = random_case(rng);
    const JointTiming timing = plan_joint_motion(c.from, c.to, c.limits);
    const double T0 = timing.fastest.duration();
    const double T = timing.blocked.next_feasible(T0 + (k % 3 == 0 ? 0.01 : 2.0) * stretch(rng) * std::max(T0, 0.1));
    // Measured: none missed in 50,000 (7 before the three ramps of the duration, 13 before the blend).
    const std::optional<JointMotion> m = motion_of_duration(c.from, c.to, c.limits, T);
    if (!m) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": no motion of " << T << " s");
    if (std::abs(m->duration() - T) > 1e-9 * std::max(1.0, T)) FAIL("case " << k << ": took " << m->duration());
    const std::string failure = check_motion(*m, c.to, c.limits);
    if (!failure.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << " in " << T << " s: " << failure);
  }
  SUCCEED(n << " durations, every one taken");
}

TEST_CASE("cruise family: its fastest member and members of longer durations reach the goal within every limit",
          "[profiles][jerk][random]") {
  // The min-time transcription's family (fastest changes of velocity around a cruise): from any states its fastest
  // member is never faster than the time optimum.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), stretch(0.0, 1.0);
  int slowed = 0;
  const int n = random_cases(2000);
  for (int k = 0; k < n; ++k) {
    const Case c = random_case(rng);
    const CruiseMotion fastest = fastest_cruise(c.from, c.to, c.limits);
    const JointMotion m = cruise_motion(JointMotion(c.from), fastest, c.limits);
    const std::string failure = check_motion(m, c.to, c.limits);
    if (!failure.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": " << failure);
    const double optimum = time_optimal_motion(c.from, c.to, c.limits).duration();
    if (m.duration() < optimum * (1.0 - 1e-9)) FAIL("case " << k << ": faster than the optimum");
    const double T = fastest.duration() * (1.0 + stretch(rng));
    if (const std::optional<CruiseMotion> longer =
            cruise_of_duration(c.from, c.to, c.limits, T, fastest.cruise_velocity)) {
      const JointMotion l = cruise_motion(JointMotion(c.from), *longer, c.limits);
      if (std::abs(l.duration() - T) > 1e-9 * T) FAIL("case " << k << ": takes " << l.duration() << " not " << T);
      const std::string f = check_motion(l, c.to, c.limits);
      if (!f.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << " in " << T << " s: " << f);
      ++slowed;
    }
  }
  CHECK(slowed > n / 2);
}

TEST_CASE("cruise family of a given duration: found wherever a dense scan of cruise velocities finds one",
          "[profiles][jerk][random]") {
  // Independent of the solver's structure (concave change durations, a miss rising in vc where the changes fit): 4,000
  // cruise velocities over [-V, V], the members whose changes fit in T, a sign change of the miss between
  // neighbours. Where the scan finds one the search must return a member of exactly T that ends at the goal.
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> stretch(0.0, 2.0);
  int bracketed = 0, found = 0;
  const int n = random_cases(2000);
  for (int k = 0; k < n; ++k) {
    const Case c = random_case(rng);
    const double T = fastest_cruise(c.from, c.to, c.limits).duration() * (1.0 + stretch(rng));
    const double V = c.limits.velocity;
    constexpr int kSamples = 4000;
    bool scan_found = false, have_previous = false;
    double previous_miss = 0.0;
    for (int s = 0; s <= kSamples && !scan_found; ++s) {
      const double vc = -V + 2.0 * V * s / kSamples;
      const VelocityChange start = velocity_change(c.from.velocity, c.from.acceleration, vc, c.limits);
      const VelocityChange end = velocity_change(c.to.velocity, -c.to.acceleration, vc, c.limits);
      const double cruise = T - start.duration - end.duration;
      if (cruise < 0.0) {
        have_previous = false;
        continue;
      }
      const double miss = c.from.position + start.displacement + vc * cruise + end.displacement - c.to.position;
      scan_found = have_previous && (miss > 0.0) != (previous_miss > 0.0);
      previous_miss = miss;
      have_previous = true;
    }
    if (!scan_found) continue;
    ++bracketed;
    const std::optional<CruiseMotion> member = cruise_of_duration(c.from, c.to, c.limits, T, -kInf);
    if (!member) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << " in " << T << " s: none found");
    const JointMotion m = cruise_motion(JointMotion(c.from), *member, c.limits);
    if (std::abs(m.duration() - T) > 1e-9 * T) FAIL("case " << k << ": takes " << m.duration() << " not " << T);
    const std::string f = check_motion(m, c.to, c.limits);
    if (!f.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << " in " << T << " s: " << f);
    ++found;
  }
  INFO(bracketed << " of " << n << " cases bracketed by the scan");
  CHECK(bracketed > n / 2);
  CHECK(found == bracketed);
}

TEST_CASE("synchronised motion: random 6-joint cases finish together at the smallest common duration",
          "[profiles][jerk][random]") {
  // 10,000 cases in CI (TRAJAN_RANDOM_SCALE=10: 100,000). No shorter common duration is feasible: below the result,
  // on a grid of 200 durations from the slowest joint's optimum, some joint has no motion of that duration; and every
  // result is marked smallest (no joint's search missed a duration: 6 of 100,000 did before the fixed-duration
  // search's three ramps).
  std::mt19937 rng(20261219);
  const int n = random_cases(10000);
  for (int k = 0; k < n; ++k) {
    const Joints j = random_joints(rng, 6);
    const std::vector<MotionState>&from = j.from, &to = j.to;
    const std::vector<MotionLimits>& limits = j.limits;
    const SynchronisedMotion s = synchronise_motions(from, to, limits);
    double slowest = 0.0;
    for (int i = 0; i < 6; ++i) {
      const double own = time_optimal_motion(from[i], to[i], limits[i]).duration();
      slowest = std::max(slowest, own);
      if (std::abs(s.joints[i].duration() - s.duration) > 1e-9 * std::max(1.0, s.duration))
        FAIL("case " << k << " joint " << i + 1 << " takes " << s.joints[i].duration() << " not " << s.duration);
      const std::string failure = check_motion(s.joints[i], to[i], limits[i]);
      if (!failure.empty()) FAIL("case " << k << " joint " << i + 1 << " " << describe(from[i], to[i], limits[i]) << ": " << failure);
    }
    if (s.duration < slowest * (1 - 1e-12)) FAIL("case " << k << ": " << s.duration << " below a joint's optimum");
    // Synchronisation starts at the timings' least common duration and returns it where no search missed it.
    std::vector<JointTiming> timing;
    for (int i = 0; i < 6; ++i) timing.push_back(plan_joint_motion(from[i], to[i], limits[i]));
    const double least = least_common_duration(timing);
    if (least > s.duration || (s.smallest && least != s.duration))
      FAIL("case " << k << ": least common duration " << least << " s, synchronised " << s.duration << " s (smallest "
                   << s.smallest << ")");
    if (!s.smallest) FAIL("case " << k << ": searched past a joint's missed duration to " << s.duration << " s");
    if (s.duration > slowest * (1 + 1e-9) && k < n / 10) {
      for (int g = 0; g < 200; ++g) {
        const double T = slowest + (s.duration - slowest) * g / 200.0;
        bool all = true;
        for (int i = 0; i < 6 && all; ++i) all = motion_of_duration(from[i], to[i], limits[i], T).has_value();
        if (all) FAIL("case " << k << ": common duration " << T << " s is feasible, below " << s.duration << " s");
      }
    }
  }
  SUCCEED(n << " cases, every one at the least common duration");
}

// A random joint of any scale (issue 15's fuzzing finds): limits from 1e-3 to 1e3, displacements from 1e-6 to 1e6
// about positions as far from zero, an eighth each with an infinite V, J, A or V and J, a sixth with zero
// displacement. Boundary accelerations only where A and J are finite, within V after ramping to zero (w0, w1).
// With `on_limit`, a fifth of the goals and a fifth of the starts also cruise at +-V (the velocity scale where V is
// infinite), so that both ends often move at the same speed: the case of a joint held at its limit through a via
// point, where the solver once took a motion of no length for one reaching a goal just ahead.
Case wide_case(std::mt19937& rng, bool on_limit = false) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), decades(-3.0, 3.0);
  const auto any_scale = [&] { return std::pow(10.0, decades(rng)); };
  for (;;) {
    Case c;
    c.limits = {any_scale(), any_scale(), any_scale()};
    switch (rng() % 8) {
      case 0: c.limits.velocity = kInf; break;
      case 1: c.limits.jerk = kInf; break;
      case 2: c.limits.acceleration = kInf; break;
      case 3: c.limits.velocity = c.limits.jerk = kInf; break;
      default: break;
    }
    const double V = std::isfinite(c.limits.velocity) ? c.limits.velocity : any_scale();
    const double A = std::isfinite(c.limits.acceleration) && std::isfinite(c.limits.jerk) ? c.limits.acceleration : 0;
    const double size = std::pow(10.0, 2.0 * decades(rng)), offset = std::pow(10.0, 2.0 * decades(rng));
    c.from = {offset * u(rng), (rng() % 2) * V * u(rng), (rng() % 3 == 0) * A * u(rng)};
    c.to = {rng() % 6 == 0 ? c.from.position : c.from.position + size * u(rng), (rng() % 2) * V * u(rng),
            (rng() % 3 == 0) * A * u(rng)};
    if (on_limit && rng() % 5 == 0) c.to = {c.to.position, rng() % 2 ? V : -V, 0.0};
    if (on_limit && rng() % 5 == 0) c.from = {c.from.position, rng() % 2 ? V : -V, 0.0};
    const double w0 = c.from.velocity + c.from.acceleration * std::abs(c.from.acceleration) / (2.0 * c.limits.jerk);
    const double w1 = c.to.velocity - c.to.acceleration * std::abs(c.to.acceleration) / (2.0 * c.limits.jerk);
    if (std::abs(w0) <= c.limits.velocity && std::abs(w1) <= c.limits.velocity) return c;
  }
}

// Each joint's states and limits, one line each, for a failure message.
std::string describe(const Joints& j) {
  std::ostringstream m;
  for (std::size_t i = 0; i < j.from.size(); ++i) {
    m << "\n  joint " << i + 1 << " " << describe(j.from[i], j.to[i], j.limits[i]);
  }
  return m.str();
}

// Empty when every joint of s lasts s.duration and reaches its goal within its limits (check_motion), else the first
// joint's failure.
std::string check_synchronised(const SynchronisedMotion& s, const Joints& j) {
  for (std::size_t i = 0; i < j.from.size(); ++i) {
    std::ostringstream m;
    m << "joint " << i + 1;
    if (std::abs(s.joints[i].duration() - s.duration) > 1e-9 * std::max(1.0, s.duration))
      return m.str() + " takes " + std::to_string(s.joints[i].duration()) + " s, not " + std::to_string(s.duration);
    const std::string failure = check_motion(s.joints[i], j.to[i], j.limits[i]);
    if (!failure.empty()) return m.str() + ": " + failure;
  }
  return {};
}

TEST_CASE("jerk-limited motion: boundary velocities on the limit, at any scale: every optimum and synchronisation "
          "reaches its goal", "[profiles][jerk][random]") {
  // 20,000 single joints and 2,000 six-joint synchronisations in CI (TRAJAN_RANDOM_SCALE=10: ten times as many). A
  // random search of this kind found 19,596 of 33.7M solves ending off the goal or finding no profile (the cases
  // above); after the fixes none of 24.9M solves and 1.25M synchronisations.
  std::mt19937 rng(20261224);
  const int n = random_cases(20000);
  for (int k = 0; k < n; ++k) {
    const Case c = wide_case(rng, true);
    std::string failure;
    try {
      failure = check_motion(time_optimal_motion(c.from, c.to, c.limits), c.to, c.limits);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    if (!failure.empty()) FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": " << failure);
  }
  for (int k = 0; k < n / 10; ++k) {
    Joints j;
    for (int i = 0; i < 6; ++i) {
      const Case c = wide_case(rng, true);
      j.from.push_back(c.from), j.to.push_back(c.to), j.limits.push_back(c.limits);
    }
    std::string failure;
    try {
      failure = check_synchronised(synchronise_motions(j.from, j.to, j.limits), j);
    } catch (const std::exception& e) {
      failure = e.what();
    }
    if (!failure.empty()) FAIL("synchronisation " << k << describe(j) << "\n  " << failure);
  }
  SUCCEED(n << " joints and " << n / 10 << " synchronisations reach their goals within their limits");
}

TEST_CASE("jerk-limited motion: the velocity-limited shortcut is the full enumeration's optimum, bit for bit",
          "[profiles][jerk][random]") {
  // time_optimal_motion takes a valid velocity-limited profile clear of its ties without solving the other families
  // (jerk_limited_motion.cc, clear_velocity_limited); plan_joint_motion always solves them all. 20,000 random cases
  // in CI, half of any scale with boundary velocities on the limit (TRAJAN_RANDOM_SCALE=10: 200,000; measured
  // identical in 26M).
  std::mt19937 rng(20261225);
  const int n = random_cases(20000);
  for (int k = 0; k < n; ++k) {
    const Case c = k % 2 ? wide_case(rng, true) : random_case(rng);
    JointMotion fastest, planned;
    try {
      fastest = time_optimal_motion(c.from, c.to, c.limits);
      planned = plan_joint_motion(c.from, c.to, c.limits).fastest;
    } catch (const std::exception& e) {
      FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": " << e.what());
    }
    bool same = fastest.phases().size() == planned.phases().size();
    for (std::size_t i = 0; same && i < fastest.phases().size(); ++i) {
      const MotionPhase &a = fastest.phases()[i], &b = planned.phases()[i];
      same = a.duration == b.duration && a.jerk == b.jerk && a.start.position == b.start.position &&
             a.start.velocity == b.start.velocity && a.start.acceleration == b.start.acceleration;
    }
    if (!same) {
      FAIL("case " << k << " " << describe(c.from, c.to, c.limits) << ": " << fastest.duration() << " s against the "
                   << "enumeration's " << planned.duration() << " s");
    }
  }
  SUCCEED(n << " cases the same");
}

TEST_CASE("synchronised motion: joints of any scale, infinite limits and long given durations synchronise",
          "[profiles][jerk][random]") {
  // 20,000 cases in CI (TRAJAN_RANDOM_SCALE=10: 200,000) of 1-6 joints, half with a minimum duration from 1e-4 to
  // 1e8 s. The fuzzer found the searches failing here: an acceleration residue of eps |a| held through a 1.4e7 s
  // cruise, a cruise velocity chained from rounded ramps, the quartic's absolute thresholds on 1e-5 s ramps, a NaN
  // tolerance at zero displacement with V and J infinite, and a tolerance blind to a position's own rounding.
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> decades(-4.0, 8.0);
  const int n = random_cases(20000);
  int verified = 0;
  for (int k = 0; k < n; ++k) {
    Joints j;
    const int joints = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < joints; ++i) {
      const Case c = wide_case(rng);
      j.from.push_back(c.from), j.to.push_back(c.to), j.limits.push_back(c.limits);
    }
    SynchronisationOptions options;
    if (rng() % 2) options.minimum_duration = std::pow(10.0, decades(rng));
    const auto describe_case = [&] {
      std::ostringstream m;
      m << "case " << k << ", minimum duration " << options.minimum_duration << describe(j);
      return m.str();
    };
    SynchronisedMotion s;
    try {
      s = synchronise_motions(j.from, j.to, j.limits, options);
    } catch (const std::exception& e) {
      FAIL(describe_case() << "\n  " << e.what());
    }
    if (s.duration < options.minimum_duration) FAIL(describe_case() << "\n  ends at " << s.duration << " s");
    const std::string failure = check_synchronised(s, j);
    if (!failure.empty()) FAIL(describe_case() << "\n  " << failure);
    ++verified;
  }
  CHECK(verified == n);
}

TEST_CASE("synchronised motion: phase synchronisation keeps the joints on the straight line", "[profiles][jerk]") {
  const std::vector<MotionState> from{{0.0, 0.2, 0.0}, {1.0, -0.4, 0.0}, {2.0, 0.0, 0.0}};
  const std::vector<MotionState> to{{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, {2.0, 0.0, 0.0}};
  const std::vector<MotionLimits> limits{{1.0, 2.0, 10.0}, {1.5, 1.0, 10.0}, {1.0, 1.0, 1.0}};
  const SynchronisedMotion s = synchronise_motions(from, to, limits, {.mode = Synchronisation::phase});
  REQUIRE(s.phase_synchronised);
  const PiecewisePolynomial q = motion_polynomial(s);
  for (int k = 0; k <= 100; ++k) {
    const Eigen::VectorXd x = q.value(s.duration * k / 100.0);
    CHECK_THAT(x[1] - 1.0, WithinAbs(-2.0 * x[0], 1e-12));
    CHECK_THAT(x[2], WithinAbs(2.0, 1e-15));
  }
  for (int i = 0; i < 3; ++i) CHECK(check_motion(s.joints[i], to[i], limits[i]).empty());
  // Not along the line: time synchronised instead, and said so.
  std::vector<MotionState> off = from;
  off[2].velocity = 0.1;
  CHECK(!synchronise_motions(off, to, limits, {.mode = Synchronisation::phase}).phase_synchronised);
  // A given minimum duration.
  CHECK_THAT(synchronise_motions(from, to, limits, {.minimum_duration = 9.0}).duration, WithinAbs(9.0, 1e-12));
}

TEST_CASE("synchronised motion: the piecewise polynomial keeps each joint's motion", "[profiles][jerk]") {
  std::mt19937 rng(7);
  const Joints j = random_joints(rng, 6);
  const SynchronisedMotion s = synchronise_motions(j.from, j.to, j.limits);
  const PiecewisePolynomial q = motion_polynomial(s);
  for (int k = 0; k <= 1000; ++k) {
    const double t = s.duration * k / 1000.0;
    for (int i = 0; i < 6; ++i) {
      const MotionState x = s.joints[i].state_at(t);
      CHECK_THAT(q.value(t)[i], WithinAbs(x.position, 1e-12));
      CHECK_THAT(q.derivative(t, 1)[i], WithinAbs(x.velocity, 1e-12));
      CHECK_THAT(q.derivative(t, 2)[i], WithinAbs(x.acceleration, 1e-11));
    }
  }
}

TEST_CASE("synchronised motion: a joint shorter than the common duration by rounding holds its end acceleration",
          "[profiles][jerk]") {
  // motion_polynomial runs every joint to the longest duration; one that ends 5e-10 s early (the fixed-duration
  // search's tolerance) must not run on with its last jerk, or the acceleration steps into the next segment.
  JointMotion early({0.0, 0.0, 0.0});
  early.append(0.2, 20.0);
  early.append(0.2 - 5e-10, -20.0);
  JointMotion full({0.0, 0.0, 0.0});
  full.append(0.2, 20.0);
  full.append(0.2, -20.0);
  SynchronisedMotion s;
  s.joints = {early, full};
  s.duration = 0.4;
  const PiecewisePolynomial q = motion_polynomial(s);
  CHECK_THAT(q.derivative_on_segment(q.num_segments() - 1, q.end_time(), 2)[0],
             WithinAbs(early.end().acceleration, 1e-15));
}

}  // namespace
}  // namespace trajan
