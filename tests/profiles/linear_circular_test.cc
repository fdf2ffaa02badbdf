#include "trajan/profiles/linear_circular.h"
#include "trajan/profiles/linear_circular_summary.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "support/random_paths.h"
#include "trajan/core/error.h"

namespace trajan {
namespace {

using test::random_path;

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

JointLimits axis_limits(const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  return {v, a, Eigen::VectorXd::Constant(v.size(), std::numeric_limits<double>::infinity())};
}

// Everything promised of a trajectory, as the first failure (empty on success): rest at both ends on the first and last
// point, velocity continuous in time, velocity and acceleration within the limits on a dense grid and on both sides of
// every speed-law break, every arc on its circle and tangent to its lines, deviations within the bound.
std::string check_trajectory(const Eigen::MatrixXd& points, const CircularBlendSize& size,
                             const LinearCircularTrajectory& t, const JointLimits& limits) {
  std::ostringstream m;
  const int n = static_cast<int>(points.rows()) - 1;
  const double T = t.duration();
  if ((t.derivative(0.0, 0) - points.row(0).transpose()).norm() > 1e-12) return "does not start on the first point";
  if ((t.derivative(T, 0) - points.row(n).transpose()).norm() > 1e-9) return "does not end on the last point";
  if (t.derivative(0.0, 1).norm() > 1e-12 || t.derivative(T, 1).norm() > 1e-9) return "not at rest at the ends";
  const PiecewisePolynomial& law = t.arc_length();
  std::vector<double> times;
  for (int k = 0; k <= 4000; ++k) times.push_back(T * k / 4000.0);
  for (double b : law.breaks()) {
    times.push_back(std::max(0.0, b - 1e-9));
    times.push_back(std::min(T, b + 1e-9));
  }
  for (double time : times) {
    const Eigen::VectorXd v = t.derivative(time, 1), a = t.derivative(time, 2);
    for (int i = 0; i < v.size(); ++i) {
      if (std::abs(v[i]) > limits.velocity[i] * (1 + 1e-9) || std::abs(a[i]) > limits.acceleration[i] * (1 + 1e-9)) {
        m << "axis " << i + 1 << " at t = " << time << ": |v| " << std::abs(v[i]) << " / " << limits.velocity[i]
          << ", |a| " << std::abs(a[i]) << " / " << limits.acceleration[i];
        return m.str();
      }
    }
  }
  for (double b : law.breaks()) {  // the velocity is continuous across every break of the speed law
    if (b == 0.0 || b == T) continue;
    const double jump = (t.derivative(b - 1e-10, 1) - t.derivative(b + 1e-10, 1)).norm();
    if (jump > 1e-6) {
      m << "velocity jumps by " << jump << " at t = " << b;
      return m.str();
    }
  }
  const LinearCircularPath& path = t.path();
  for (int j = 0; j < static_cast<int>(path.pieces().size()); ++j) {
    const PathPiece& p = path.pieces()[j];
    if (j > 0) {  // pieces join with a common tangent (C1 path)
      const PathPiece& q = path.pieces()[j - 1];
      const double gap = (path.derivative(j, p.start_s, 0) - path.derivative(j - 1, q.start_s + q.length, 0)).norm();
      const bool reversal = !p.is_arc && !q.is_arc;
      const double turn = (path.derivative(j, p.start_s, 1) - path.derivative(j - 1, q.start_s + q.length, 1)).norm();
      if (gap > 1e-12 || (!reversal && turn > 1e-9)) {
        m << "pieces " << j - 1 << " and " << j << " meet with a gap " << gap << " and a turn " << turn;
        return m.str();
      }
    }
    if (!p.is_arc) continue;
    for (double f : {0.0, 0.3, 0.5, 1.0}) {
      const double r = (path.derivative(j, p.start_s + f * p.length, 0) - p.centre).norm();
      if (std::abs(r - p.radius) > 1e-12 * std::max(1.0, p.radius)) return "an arc point is off its circle";
    }
    // The deviation: the distance from the via point to the arc's midpoint, r (1 / cos(alpha / 2) - 1).
    const Eigen::VectorXd via = points.row(p.via_point).transpose();
    const double distance = (path.derivative(j, p.start_s + p.length / 2.0, 0) - via).norm();
    if (std::abs(distance - path.deviation(p.via_point)) > 1e-12) return "the deviation is not the arc's distance";
    if (size.radius && p.radius != *size.radius) return "an arc of another radius than the given one";
    if (size.deviation && distance > *size.deviation * (1 + 1e-12)) return "a via point passed farther than allowed";
  }
  return {};
}

TEST_CASE("linear-circular: a square's corners become quarter circles of the radius, deviation r (sqrt 2 - 1)",
          "[profiles][linear-circular]") {
  Eigen::MatrixXd points(5, 2);
  points << 0, 0, 1, 0, 1, 1, 0, 1, 0, 0;
  const CircularBlendSize size{.radius = 0.2, .deviation = {}};
  const LinearCircularPath path(points, size);
  REQUIRE(path.pieces().size() == 7);  // 4 lines, 3 arcs
  for (int k = 1; k <= 3; ++k) CHECK_THAT(path.deviation(k), WithinRel(0.2 * (std::sqrt(2.0) - 1.0), 1e-12));
  const PathPiece& arc = path.pieces()[1];
  CHECK(arc.is_arc);
  CHECK_THAT(arc.angle, WithinRel(M_PI / 2, 1e-12));
  CHECK_THAT(arc.length, WithinRel(0.2 * M_PI / 2, 1e-12));
  CHECK((arc.centre - Eigen::Vector2d(0.8, 0.2)).norm() < 1e-12);
  CHECK_THAT(path.length(), WithinRel(4.0 - 3 * 0.4 + 3 * 0.2 * M_PI / 2, 1e-12));

  const JointLimits limits = axis_limits(Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(1.0, 1.0));
  const LinearCircularTrajectory t(path, limits);
  CHECK(check_trajectory(points, size, t, limits) == "");
  // The arcs run at the centripetal limit w^2 / r = amax (their tangent and normal reach 1 along each axis).
  const double s_mid = arc.start_s + arc.length / 2.0;
  double t_mid = 0.0;
  for (int k = 0; k < t.arc_length().num_segments(); ++k) {
    const double a = t.arc_length().breaks()[k], b = t.arc_length().breaks()[k + 1];
    if (t.arc_length().value(a)[0] <= s_mid && s_mid <= t.arc_length().value(b)[0]) t_mid = (a + b) / 2.0;
  }
  CHECK_THAT(t.derivative(t_mid, 1).norm(), WithinRel(std::sqrt(0.2 * 1.0), 1e-9));
  CHECK_THAT(t.derivative(t_mid, 2).norm(), WithinRel(1.0, 1e-9));
}

TEST_CASE("linear-circular: a deviation bound, a radius that does not fit, straight and reversing via points",
          "[profiles][linear-circular]") {
  Eigen::MatrixXd points(3, 2);
  points << 0, 0, 1, 0, 1, 1;
  // Deviation 0.01 at a right angle: r = 0.01 / (sqrt 2 - 1).
  const LinearCircularPath bounded(points, {.radius = {}, .deviation = 0.01});
  CHECK_THAT(bounded.deviation(1), WithinRel(0.01, 1e-12));
  CHECK_THAT(bounded.pieces()[1].radius, WithinRel(0.01 / (std::sqrt(2.0) - 1.0), 1e-12));
  // A radius whose tangent points would pass the segments' midpoints.
  CHECK_THROWS_WITH(LinearCircularPath(points, {.radius = 0.6, .deviation = {}}),
                    Contains("blend radius 0.6 does not fit at waypoints[1]") && Contains("largest radius that fits "
                                                                                          "there is 0.5"));
  CHECK_NOTHROW(LinearCircularPath(points, {.radius = 0.5, .deviation = {}}));
  CHECK_THROWS_WITH(LinearCircularPath(points, {}), Contains("needs blend.radius or blend.deviation"));
  CHECK_THROWS_WITH(LinearCircularPath(points, {.radius = -1.0, .deviation = {}}),
                    Contains("radius -1 must be positive"));
  Eigen::MatrixXd twice(3, 2);
  twice << 0, 0, 0, 0, 1, 1;
  CHECK_THROWS_WITH(LinearCircularPath(twice, {.radius = 0.1, .deviation = {}}),
                    Contains("waypoints[1] equals waypoints[0]"));

  const JointLimits limits = axis_limits(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(2.0, 2.0));
  // Straight through: one line, the move of the two end points.
  Eigen::MatrixXd straight(3, 2);
  straight << 0, 0, 1, 1, 2, 2;
  const LinearCircularPath line(straight, {.radius = 0.1, .deviation = {}});
  CHECK(line.pieces().size() == 1);
  CHECK(line.deviation(1) == 0.0);
  // A reversal has no tangent arc: the path stops at the via point and turns back.
  Eigen::MatrixXd back(3, 2);
  back << 0, 0, 1, 0, 0, 0;
  const LinearCircularTrajectory reverse(LinearCircularPath(back, {.radius = 0.1, .deviation = {}}), limits);
  REQUIRE(reverse.path().pieces().size() == 2);
  CHECK(check_trajectory(back, {.radius = 0.1, .deviation = {}}, reverse, limits) == "");
  CHECK_THAT(reverse.derivative(reverse.duration() / 2.0, 0)[0], WithinAbs(1.0, 1e-12));
  CHECK(reverse.derivative(reverse.duration() / 2.0, 1).norm() < 1e-12);
  CHECK_THROWS_WITH(LinearCircularTrajectory(line, axis_limits(Eigen::Vector2d(1.0, 1.0),
                                                                Eigen::Vector2d(2.0, INFINITY))),
                    Contains("axis 2 has 1 and inf"));
}

TEST_CASE("linear-circular: random paths in R^2 .. R^6 keep every promise (300 cases)", "[profiles][linear-circular]") {
  std::mt19937 rng(1512);
  std::uniform_real_distribution<double> blend(0.001, 0.2);
  for (int c = 0; c < 300; ++c) {
    const auto [points, v, a] = random_path(rng, 2 + c % 5);
    const CircularBlendSize size = c % 2 ? CircularBlendSize{.radius = {}, .deviation = blend(rng)}
                                         : CircularBlendSize{.radius = blend(rng) / 4.0, .deviation = {}};
    std::ostringstream input;
    input << "points\n" << points << "\nvmax " << v.transpose() << "\namax " << a.transpose() << "\nradius "
          << size.radius.value_or(0) << " deviation " << size.deviation.value_or(0);
    INFO(input.str());
    std::optional<LinearCircularPath> path;
    try {
      path.emplace(points, size);
    } catch (const InvalidInput& e) {
      REQUIRE(size.radius);  // only a given radius can fail to fit
      CHECK_THAT(e.what(), Contains("does not fit"));
      continue;
    }
    const JointLimits limits = axis_limits(v, a);
    const LinearCircularTrajectory t(*path, limits);
    REQUIRE(check_trajectory(points, size, t, limits) == "");
  }
}

// The exact summary against dense sampling of every speed-law segment on its own (inside it, so that a step at a
// break is not smeared): no sampled peak above the exact one, the exact one within the sampling's reach of the
// samples (an arc's crest between two samples is missed by at most (dtheta)^2 / 2 of the peak), the RMS acceleration
// equal to Simpson's rule, and the jerk infinite exactly on the axes whose acceleration steps.
std::string check_summary(const LinearCircularTrajectory& t, const JointLimits& limits) {
  const TrajectorySummary s = summarise(t, limits);
  const PiecewisePolynomial& law = t.arc_length();
  const int axes = static_cast<int>(limits.velocity.size()), steps = 2000;
  Eigen::VectorXd peak_v = Eigen::VectorXd::Zero(axes), peak_a = peak_v, peak_j = peak_v, squared_a = peak_v;
  Eigen::VectorXd step = peak_v, previous = peak_v;
  for (int k = 0; k < law.num_segments(); ++k) {
    const double t0 = law.breaks()[static_cast<std::size_t>(k)], t1 = law.breaks()[static_cast<std::size_t>(k) + 1];
    const double inset = 1e-12 * t.duration(), h = (t1 - t0 - 2.0 * inset) / steps;
    for (int m = 0; m <= steps; ++m) {
      const std::array<Eigen::VectorXd, 4> x = t.derivatives(t0 + inset + m * h);
      peak_v = peak_v.cwiseMax(x[1].cwiseAbs());
      peak_a = peak_a.cwiseMax(x[2].cwiseAbs());
      peak_j = peak_j.cwiseMax(x[3].cwiseAbs());
      const double weight = (m == 0 || m == steps) ? 1.0 : (m % 2 ? 4.0 : 2.0);
      squared_a += weight * h / 3.0 * x[2].cwiseAbs2();
      if (m == 0) step = step.cwiseMax((x[2] - previous).cwiseAbs());
      if (m == steps) previous = x[2];
    }
  }
  step = step.cwiseMax(previous.cwiseAbs());
  std::ostringstream m;
  for (int i = 0; i < axes; ++i) {
    const auto compare = [&](const char* what, double exact, double sampled) {
      if (sampled > exact * (1 + 1e-9) + 1e-12 || exact > sampled * (1 + 1e-5) + 1e-12) {
        m << "axis " << i + 1 << " " << what << ": exact " << exact << ", sampled " << sampled << "\n";
      }
    };
    compare("peak |v|", s.peak_velocity[i], peak_v[i]);
    compare("peak |a|", s.peak_acceleration[i], peak_a[i]);
    const double rms = std::sqrt(squared_a[i] / t.duration());
    if (std::abs(s.rms_acceleration[i] - rms) > 1e-7 * std::max(1.0, rms)) {
      m << "axis " << i + 1 << " rms acceleration " << s.rms_acceleration[i] << ", Simpson " << rms << "\n";
    }
    const bool steps_here = step[i] > 1e-6 * std::max(1.0, peak_a[i]);
    if (steps_here != std::isinf(s.peak_jerk[i]) || steps_here != std::isinf(s.jerk_integral[i])) {
      m << "axis " << i + 1 << " acceleration step " << step[i] << " but peak jerk " << s.peak_jerk[i] << "\n";
    }
    if (!steps_here) compare("peak |j|", s.peak_jerk[i], peak_j[i]);
    if (std::abs(s.ratio_velocity[i] - s.peak_velocity[i] / limits.velocity[i]) > 1e-15) m << "ratio_v wrong\n";
  }
  return m.str();
}

TEST_CASE("linear-circular summary: exact extrema and integrals on the square and 100 random paths",
          "[profiles][linear-circular]") {
  // The square at z = 0.3 with a rise (problems/linear_circular_square.yaml): the lines reach 0.25 m/s and 1 m/s^2
  // on x and y; z stays still on the first two lines and the arc between them, so its acceleration steps only where
  // the rise begins.
  Eigen::MatrixXd square(5, 3);
  square << 0.4, -0.2, 0.3, 0.6, -0.2, 0.3, 0.6, 0.2, 0.3, 0.4, 0.2, 0.4, 0.4, -0.2, 0.3;
  const JointLimits limits = axis_limits(Eigen::Vector3d::Constant(0.25), Eigen::Vector3d::Constant(1.0));
  const LinearCircularTrajectory t(LinearCircularPath(square, {.radius = 0.05, .deviation = {}}), limits);
  const TrajectorySummary s = summarise(t, limits);
  CHECK_THAT(s.peak_velocity[0], WithinRel(0.25, 1e-12));
  CHECK_THAT(s.peak_acceleration[1], WithinRel(1.0, 1e-12));
  CHECK(s.max_violation < 1e-12);
  CHECK(check_summary(t, limits) == "");
  // A path in the plane z = 0: the z axis never moves, so its peaks and integrals are 0, not an impulse.
  Eigen::MatrixXd flat(4, 3);
  flat << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  const LinearCircularTrajectory f(LinearCircularPath(flat, {.radius = 0.2, .deviation = {}}), limits);
  const TrajectorySummary fs = summarise(f, limits);
  CHECK(fs.peak_jerk[2] == 0.0);
  CHECK(fs.jerk_integral[2] == 0.0);
  CHECK(std::isinf(fs.peak_jerk[0]));
  CHECK(check_summary(f, limits) == "");

  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> deviation(0.001, 0.2);
  for (int c = 0; c < 100; ++c) {
    const auto [points, v, a] = random_path(rng, 2 + c % 5);
    std::ostringstream input;
    input << "points\n" << points << "\nvmax " << v.transpose() << "\namax " << a.transpose();
    INFO(input.str());
    const JointLimits random_limits = axis_limits(v, a);
    const LinearCircularTrajectory r(LinearCircularPath(points, {.radius = {}, .deviation = deviation(rng)}),
                                     random_limits);
    REQUIRE(check_summary(r, random_limits) == "");
  }
}

}  // namespace
}  // namespace trajan
