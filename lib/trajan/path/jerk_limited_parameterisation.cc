#include "trajan/path/jerk_limited_parameterisation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <sstream>
#include <utility>

#include "trajan/core/error.h"
#include "trajan/core/polynomial.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/path/jerk_limited_transcription.h"
#include "trajan/path/path_grid.h"

namespace trajan {
namespace {

// q(s(t)) and s(t) from the NLP's point, slowed down by `scale`.
std::pair<PiecewisePolynomial, PiecewisePolynomial> timed_path(const PiecewisePolynomial& path,
                                                                const std::vector<GridPoint>& grid,
                                                                const JerkLimitedTranscription& nlp, const Eigen::VectorXd& z) {
  const int n = path.num_joints(), intervals = static_cast<int>(grid.size()) - 1;
  std::vector<double> breaks{0.0}, coefficients, timing;
  for (int i = 0; i < intervals; ++i) {
    const GridPoint& g = grid[i];
    const double t = z[nlp.h(i)], v = z[nlp.v(i)], w0 = z[nlp.w(i)], w1 = z[nlp.w(i + 1)];
    breaks.push_back(breaks.back() + t);
    const double sigma0 = g.s - path.breaks()[g.segment];
    const std::array<double, 4> sigma{sigma0, v, 0.5 * w0, (w1 - w0) / (6.0 * t)};
    for (int j = 0; j < n; ++j) {
      const std::vector<double> c = polynomial::composed(path.coefficients(g.segment, j), sigma);
      coefficients.insert(coefficients.end(), c.begin(), c.end());
    }
    timing.insert(timing.end(), {g.s, v, 0.5 * w0, (w1 - w0) / (6.0 * t)});
  }
  std::vector<double> timing_breaks = breaks;
  return {PiecewisePolynomial(std::move(breaks), n, 3 * path.degree(), std::move(coefficients)),
          PiecewisePolynomial(std::move(timing_breaks), 1, 3, std::move(timing))};
}

// The uniform slow-down the kinematic limits need: |qd|, |qdd|, |qddd| at the exact extrema of the polynomials
// (by factor, factor^2, factor^3), and the path speed against options.speed_limit at the extrema of sdot (exact where
// the speed limit is constant along each grid interval, as a feed along one G-code run). Computed once: a slow-down
// scales each of them by its power exactly.
double kinematic_scale(const PiecewisePolynomial& q, const PiecewisePolynomial& timing, const JointLimits& limits,
                       const ParameterisationOptions& options) {
  double scale = 1.0;
  const std::vector<PeakValue> v = q.peak_abs(1), a = q.peak_abs(2), j = q.peak_abs(3);
  for (int i = 0; i < q.num_joints(); ++i) {
    scale = std::max({scale, v[i].value / limits.velocity[i], std::sqrt(a[i].value / limits.acceleration[i]),
                      std::cbrt(j[i].value / limits.jerk[i])});
  }
  for (int k = 0; options.speed_limit && k < timing.num_segments(); ++k) {
    const std::span<const double> c = timing.coefficients(k, 0);  // s = c0 + c1 tau + c2 tau^2 + c3 tau^3
    const double length = timing.breaks()[k + 1] - timing.breaks()[k];
    std::array<double, 3> at{0.0, length, 0.0};
    const double peak = c[3] != 0.0 ? -c[2] / (3.0 * c[3]) : -1.0;  // where sddot = 2 c2 + 6 c3 tau vanishes
    const int count = peak > 0.0 && peak < length ? 3 : 2;
    at[2] = peak;
    for (int m = 0; m < count; ++m) {
      const double tau = at[m], speed = c[1] + tau * (2.0 * c[2] + 3.0 * c[3] * tau);
      const double s = c[0] + tau * (c[1] + tau * (c[2] + tau * c[3]));
      scale = std::max(scale, speed / options.speed_limit(s));
    }
  }
  return scale;
}

// max |tau| / tau_max at the grid points and kTorqueChecksPerInterval points inside each interval.
double torque_use(const PiecewisePolynomial& q, const Robot& robot) {
  double use = 0.0;
  for (int k = 0; k < q.num_segments(); ++k) {
    for (int m = 0; m <= kTorqueChecksPerInterval; ++m) {
      const double t = q.breaks()[k] + (q.breaks()[k + 1] - q.breaks()[k]) * m / (kTorqueChecksPerInterval + 1);
      const Eigen::VectorXd tau = inverse_dynamics(robot, q.derivative_on_segment(k, t, 0),
                                                   q.derivative_on_segment(k, t, 1), q.derivative_on_segment(k, t, 2));
      for (int i = 0; i < q.num_joints(); ++i) use = std::max(use, std::abs(tau[i]) / robot.links[i].torque_limit);
    }
  }
  return use;
}

// The stage's grid: uniform in TOPP-RA's time (a grid uniform in s leaves the start from rest one long interval of
// constant path jerk, where the fastest jerk ramps take milliseconds), with every break of the path.
std::vector<double> time_uniform_grid(const PiecewisePolynomial& path, const TimeOptimalPath& fastest,
                                      const ParameterisationOptions& options) {
  const std::vector<double>& breaks = path.breaks();
  // A time point within rounding of a break gives way to it: an interval ending just short of a break would span
  // two of the path's polynomials.
  const double resolution = 1e-9 * path.duration();
  std::vector<double> s = breaks;
  for (int k = 1; k < options.jerk_grid_intervals; ++k) {
    const double at = fastest.timing.value(fastest.duration() * k / options.jerk_grid_intervals)[0];
    const auto next = std::lower_bound(breaks.begin(), breaks.end(), at);
    const bool near_next = next != breaks.end() && *next - at <= resolution;
    const bool near_previous = next != breaks.begin() && at - *(next - 1) <= resolution;
    if (!near_next && !near_previous) s.push_back(at);
  }
  std::sort(s.begin(), s.end());
  s.erase(std::unique(s.begin(), s.end(), [&](double a, double b) { return b - a <= resolution; }), s.end());
  s.front() = path.start_time();
  s.back() = path.end_time();
  return s;
}

// TOPP-RA's profile on another grid: sdot^2 is linear in s on each of its intervals (sddot constant there), and an
// interval whose sdot^2 is linear takes 2 delta / (sdot_0 + sdot_1).
JerkLimitedTranscription::Seed seed_on(const std::vector<GridPoint>& grid, const TimeOptimalPath& fastest) {
  JerkLimitedTranscription::Seed seed;
  for (const GridPoint& g : grid) {
    const auto above = std::upper_bound(fastest.s.begin(), fastest.s.end(), g.s);
    const std::size_t i = std::clamp<std::size_t>(above - fastest.s.begin(), 1, fastest.s.size() - 1);
    const double f = (g.s - fastest.s[i - 1]) / (fastest.s[i] - fastest.s[i - 1]);
    seed.x.push_back(std::max(0.0, fastest.x[i - 1] + f * (fastest.x[i] - fastest.x[i - 1])));
  }
  for (std::size_t i = 0; i + 1 < grid.size(); ++i) {
    seed.durations.push_back(2.0 * (grid[i + 1].s - grid[i].s) / (std::sqrt(seed.x[i]) + std::sqrt(seed.x[i + 1])));
  }
  return seed;
}

}  // namespace

TimeOptimalPath jerk_limited_parameterisation(const PiecewisePolynomial& path, const JointLimits& limits,
                                              const ParameterisationOptions& options, const TimeOptimalPath& fastest,
                                              const optimise::NlpOptions& nlp_options) {
  if (options.start_speed != 0.0 || options.end_speed != 0.0) {
    std::ostringstream m;
    m << "path-min-time: the jerk-limited stage starts and ends at rest; the path speeds at the ends are "
      << options.start_speed << " and " << options.end_speed;
    throw InvalidInput(m.str());
  }
  if (options.jerk_grid_intervals < 2 || options.jerk_grid_intervals > 1000000) {
    throw InvalidInput("path-min-time: jerk_grid_intervals = " + std::to_string(options.jerk_grid_intervals) +
                       " must lie in [2, 1e6]");
  }
  const std::vector<GridPoint> grid =
      path_grid_at(path, limits, options, time_uniform_grid(path, fastest, options));
  const JerkLimitedTranscription nlp(grid, limits, options.robot, seed_on(grid, fastest));
  JerkStage stage{true, optimise::solve_with_ipopt(nlp, nlp_options), fastest.duration(), 1.0};
  const Eigen::VectorXd& z = stage.solver.x;
  auto [q, timing] = timed_path(path, grid, nlp, z);
  // The limits are collocated at the grid points: slow down uniformly until they hold everywhere (kinematic ones
  // exactly, by their powers of the factor; the torque, whose gravity part does not scale, by repeated steps).
  double scale = kinematic_scale(q, timing, limits, options);
  for (int attempt = 0; options.robot != nullptr && attempt < 50; ++attempt) {
    const double torque = torque_use(q.time_scaled(scale), *options.robot);
    if (torque <= 1.0) break;
    scale *= 1.0 + std::max(torque - 1.0, 1e-9);
  }
  stage.time_scale = scale;
  std::vector<double> s, x;
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    s.push_back(grid[i].s);
    x.push_back(std::pow(z[nlp.v(i)] / scale, 2));
  }
  return {q.time_scaled(scale), timing.time_scaled(scale), std::move(s), std::move(x), {}, fastest.friction_passes,
          std::move(stage)};
}

TimeOptimalPath parameterise_path(const PiecewisePolynomial& path, const JointLimits& limits,
                                  const ParameterisationOptions& options, const optimise::NlpOptions& nlp) {
  TimeOptimalPath fastest = time_optimal_parameterisation(path, limits, options);
  if (!limits.jerk.array().isFinite().any()) return fastest;
  return jerk_limited_parameterisation(path, limits, options, fastest, nlp);
}

}  // namespace trajan
