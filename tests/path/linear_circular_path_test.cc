// path-min-time along the linear-circular path (issue 21, item 1): the lines and arcs as polynomials, and the
// time-optimal parameterisation on them against an independent lower bound and the feed planner.

#include "trajan/path/linear_circular_path.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "support/random_paths.h"
#include "trajan/path/jerk_limited_parameterisation.h"
#include "trajan/path/path_grid.h"

using Catch::Matchers::Contains;
using namespace trajan;
using namespace trajan::test;

namespace {

JointLimits axis_limits(const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  JointLimits l = JointLimits::unlimited(static_cast<int>(v.size()));
  l.velocity = v;
  l.acceleration = a;
  return l;
}

std::string describe(const Eigen::MatrixXd& points, const CircularBlendSize& size, const JointLimits& l) {
  std::ostringstream m;
  m << "points\n" << points << "\nvmax " << l.velocity.transpose() << "\namax " << l.acceleration.transpose()
    << "\ndeviation " << size.deviation.value_or(0) << " radius " << size.radius.value_or(0);
  return m.str();
}

// The path's exact derivatives q' = d and q'' = k at arc length s, seen from one piece.
struct PhasePoint {
  double s;
  Eigen::VectorXd d, k;
  bool corner;  // a reversal: passed at rest
};

// The sddot range [lo, hi] that keeps every axis within its acceleration limit at sdot^2 = x (|d_i u + k_i x| <= A_i,
// an interval of u per axis); empty (lo > hi) when x is beyond the velocity limit or no u fits.
std::pair<double, double> acceleration_range(const PhasePoint& p, const JointLimits& l, double x) {
  double lo = -INFINITY, hi = INFINITY;
  for (int i = 0; i < p.d.size(); ++i) {
    if (p.d[i] * p.d[i] * x > l.velocity[i] * l.velocity[i]) return {1.0, 0.0};
    const double A = l.acceleration[i];
    if (std::abs(p.d[i]) < 1e-14) {
      if (std::abs(p.k[i]) * x > A) return {1.0, 0.0};
      continue;
    }
    const double a = (-A - p.k[i] * x) / p.d[i], b = (A - p.k[i] * x) / p.d[i];
    lo = std::max(lo, std::min(a, b));
    hi = std::min(hi, std::max(a, b));
  }
  return {lo, hi};
}

// The largest feasible sdot^2 at a point (the maximum velocity curve), by bisection from x, which is infeasible.
double largest_feasible_x(const PhasePoint& p, const JointLimits& l, double x) {
  double lo = 0.0, hi = x;
  for (int it = 0; it < 100 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    const auto [u_lo, u_hi] = acceleration_range(p, l, mid);
    (u_lo <= u_hi ? lo : hi) = mid;
  }
  return lo;
}

// A lower bound on the time of any motion along the path from rest to rest within the velocity and acceleration
// limits, by the classic numerical integration in the phase plane (Bobrow, Dubowsky & Gibson 1985), independent of
// the reachability analysis: sdot^2 integrated forward from rest at the largest sddot and backward from rest at the
// largest deceleration, each held at the maximum velocity curve, on a fine grid of each piece (its exact
// derivatives; both sides at every junction, 0 at a reversal). No feasible profile exceeds either curve (the
// comparison principle), so none is faster than their minimum: up to the integration's error, O(step).
double phase_plane_time(const LinearCircularPath& path, const JointLimits& l, int steps) {
  std::vector<PhasePoint> points;
  const std::vector<PathPiece>& pieces = path.pieces();
  for (int p = 0; p < static_cast<int>(pieces.size()); ++p) {
    const PathPiece& piece = pieces[p];
    const int m = std::max(2, static_cast<int>(std::ceil(steps * piece.length / path.length())));
    const bool reversal_before = p > 0 && !piece.is_arc && !pieces[p - 1].is_arc;
    const bool reversal_after = p + 1 < static_cast<int>(pieces.size()) && !piece.is_arc && !pieces[p + 1].is_arc;
    for (int j = 0; j <= m; ++j) {
      const double s = piece.start_s + piece.length * j / m;
      points.push_back({s, path.derivative(p, s, 1), path.derivative(p, s, 2),
                        (j == 0 && reversal_before) || (j == m && reversal_after)});
    }
  }
  const std::size_t n = points.size();
  const auto held = [&](const PhasePoint& p, double x) {  // x held at the curve, and at rest at a reversal
    if (p.corner) return 0.0;
    const auto [lo, hi] = acceleration_range(p, l, x);
    return lo <= hi ? x : largest_feasible_x(p, l, x);
  };
  std::vector<double> forward(n, 0.0), backward(n, 0.0);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double h = points[j + 1].s - points[j].s;
    forward[j + 1] = held(points[j + 1], forward[j] + 2.0 * h * acceleration_range(points[j], l, forward[j]).second);
  }
  for (std::size_t j = n - 1; j > 0; --j) {
    const double h = points[j].s - points[j - 1].s;
    backward[j - 1] = held(points[j - 1], backward[j] - 2.0 * h * acceleration_range(points[j], l, backward[j]).first);
  }
  double time = 0.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double h = points[j + 1].s - points[j].s;
    if (h > 0.0) {
      time += 2.0 * h / (std::sqrt(std::min(forward[j], backward[j])) +
                         std::sqrt(std::min(forward[j + 1], backward[j + 1])));
    }
  }
  return time;
}

}  // namespace

TEST_CASE("the linear-circular path as polynomials: on its lines and circles, q' continuous, q'' stepping only where "
          "a line meets an arc (random paths in R^2 .. R^6)",
          "[path][linear-circular]") {
  std::mt19937 rng(2112);
  std::uniform_real_distribution<double> blend(0.001, 0.2);
  double worst_position = 0.0, worst_curvature = 0.0;
  for (int c = 0; c < 60; ++c) {
    const auto [points, v, a] = random_path(rng, 2 + c % 5);
    const CircularBlendSize size{.radius = {}, .deviation = blend(rng)};
    INFO(describe(points, size, axis_limits(v, a)));
    const LinearCircularPath exact(points, size);
    const PiecewisePolynomial path = polynomial_path(exact);
    REQUIRE(path.duration() == Approx(exact.length()).epsilon(1e-12));
    for (int k = 0; k < path.num_segments(); ++k) {
      const double from = path.breaks()[k], to = path.breaks()[k + 1];
      int piece = 0;
      while (piece + 1 < static_cast<int>(exact.pieces().size()) &&
             exact.pieces()[piece + 1].start_s <= 0.5 * (from + to)) {
        ++piece;
      }
      const PathPiece& p = exact.pieces()[piece];
      const double curvature = p.is_arc ? 1.0 / p.radius : 0.0;
      for (int j = 0; j <= 20; ++j) {
        const double s = from + (to - from) * j / 20.0;
        const double position = (path.derivative_on_segment(k, s, 0) - exact.derivative(piece, s, 0)).norm();
        const double tangent = (path.derivative_on_segment(k, s, 1) - exact.derivative(piece, s, 1)).norm();
        const double bend = (path.derivative_on_segment(k, s, 2) - exact.derivative(piece, s, 2)).norm();
        CHECK(position <= 3.1e-13 * p.radius + 1e-14 * (1.0 + exact.derivative(piece, s, 0).norm()));
        CHECK(tangent <= 1e-10);
        CHECK(bend <= 5e-9 * curvature + 1e-12);
        worst_position = std::max(worst_position, p.is_arc ? position / p.radius : 0.0);
        worst_curvature = std::max(worst_curvature, p.is_arc ? bend / curvature : 0.0);
      }
      if (k == 0) continue;
      // A step exactly where a line meets an arc (or a reversal), never between two pieces of one arc.
      int previous = 0;
      while (previous + 1 < static_cast<int>(exact.pieces().size()) &&
             exact.pieces()[previous + 1].start_s <= from - 1e-12 * exact.length()) {
        ++previous;
      }
      CHECK(path_steps_at(path, k) == (previous != piece));
    }
  }
  WARN("largest position error / r on the arcs " << worst_position << ", q'' error / curvature " << worst_curvature);
}

TEST_CASE("path-min-time on linear-circular paths: within every limit, faster than the feed planner and within 0.5 % "
          "of an independent lower bound (random paths in R^2 .. R^6)",
          "[path][linear-circular]") {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> blend(0.01, 0.2);
  double worst_gap = 0.0, best_gain = 0.0;
  for (int c = 0; c < 40; ++c) {
    const auto [points, v, a] = random_path(rng, 2 + c % 5);
    const CircularBlendSize size{.radius = {}, .deviation = blend(rng)};
    const JointLimits limits = axis_limits(v, a);
    INFO(describe(points, size, limits));
    const LinearCircularPath exact(points, size);
    const TimeOptimalPath t = parameterise_path(polynomial_path(exact), limits, {});
    const std::vector<PeakValue> peak_v = t.trajectory.peak_abs(1), peak_a = t.trajectory.peak_abs(2);
    for (int i = 0; i < limits.velocity.size(); ++i) {
      CHECK(peak_v[i].value <= limits.velocity[i] * (1.0 + 1e-9));
      CHECK(peak_a[i].value <= limits.acceleration[i] * (1.0 + 1e-9));
    }
    CHECK((t.trajectory.value(t.duration()) - points.bottomRows<1>().transpose()).norm() <= 1e-9);
    const double bound = phase_plane_time(exact, limits, 100000);
    const double planner = LinearCircularTrajectory(exact, limits).duration();
    INFO("path-min-time " << t.duration() << " s, lower bound " << bound << " s, feed planner " << planner << " s");
    CHECK(t.duration() >= bound * (1.0 - 1e-9));
    CHECK(t.duration() <= bound * 1.005);  // 0.40 % measured at the grid's default 1,000 intervals
    CHECK(t.duration() <= planner * (1.0 + 1e-9));
    worst_gap = std::max(worst_gap, t.duration() / bound - 1.0);
    best_gain = std::max(best_gain, 1.0 - t.duration() / planner);
  }
  WARN("path-min-time at most " << 100 * worst_gap << " % above the lower bound; up to " << 100 * best_gain
                                << " % faster than the feed planner");
}

TEST_CASE("path-min-time on a linear-circular path: a reversal is passed at rest; jerk limits are refused where the "
          "curvature steps",
          "[path][linear-circular]") {
  Eigen::MatrixXd points(4, 2);
  points << 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 0.5, 0.5;  // out, straight back (a reversal), then a turn
  const LinearCircularPath exact(points, {.radius = 0.1, .deviation = {}});
  const PiecewisePolynomial path = polynomial_path(exact);
  JointLimits limits = axis_limits(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(2.0, 2.0));
  const TimeOptimalPath t = parameterise_path(path, limits, {});
  const auto at = std::find(t.s.begin(), t.s.end(), 1.0);  // the reversal, at arc length 1
  REQUIRE(at != t.s.end());
  CHECK(t.x[static_cast<std::size_t>(at - t.s.begin())] == 0.0);
  CHECK(t.duration() >= phase_plane_time(exact, limits, 100000) * (1.0 - 1e-9));
  limits.jerk.setConstant(50.0);
  CHECK_THROWS_WITH(parameterise_path(path, limits, {}), Contains("curvature steps at s = 1 ") &&
                                                             Contains("jerk limits need a path with continuous"));
}

TEST_CASE("the linear-circular trajectory in polynomials (compare's row) equals the exact one: position, velocity "
          "and acceleration at 2,000 times each of 30 random paths",
          "[path][linear-circular]") {
  std::mt19937 rng(3003);
  std::uniform_real_distribution<double> blend(0.01, 0.2);
  for (int c = 0; c < 30; ++c) {
    const auto [points, v, a] = random_path(rng, 2 + c % 5);
    const CircularBlendSize size{.radius = {}, .deviation = blend(rng)};
    const JointLimits limits = axis_limits(v, a);
    INFO(describe(points, size, limits));
    const LinearCircularTrajectory exact(LinearCircularPath(points, size), limits);
    const PiecewisePolynomial timed = polynomial_trajectory(exact);
    REQUIRE(timed.duration() == Approx(exact.duration()).epsilon(1e-14));
    for (int k = 0; k <= 2000; ++k) {
      const double t = exact.duration() * k / 2000.0;
      const std::array<Eigen::VectorXd, 4> d = exact.derivatives(t);
      INFO("t = " << t);
      CHECK((timed.derivative(t, 0) - d[0]).norm() <= 1e-12);
      CHECK((timed.derivative(t, 1) - d[1]).norm() <= 1e-9 * (1.0 + d[1].norm()));
      CHECK((timed.derivative(t, 2) - d[2]).norm() <= 1e-6 * (1.0 + d[2].norm()));
    }
  }
}
