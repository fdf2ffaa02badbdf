#include "trajan/path/jerk_limited_parameterisation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "trajan/core/error.h"
#include "trajan/path/jerk_limited_transcription.h"
#include "trajan/path/path_grid.h"
#include "trajan/path/timed_path.h"
#include "trajan/path/uniform_slow_down.h"

namespace trajan {
namespace {

// s(t) from the NLP's point, and q(s(t)) composed from it (timed_path.h).
std::pair<PiecewisePolynomial, PiecewisePolynomial> timed_path(const PiecewisePolynomial& path,
                                                                const std::vector<GridPoint>& grid,
                                                                const JerkLimitedTranscription& nlp, const Eigen::VectorXd& z) {
  const int intervals = static_cast<int>(grid.size()) - 1;
  std::vector<double> breaks{0.0}, timing;
  for (int i = 0; i < intervals; ++i) {
    const double t = z[nlp.h(i)], v = z[nlp.v(i)], w0 = z[nlp.w(i)], w1 = z[nlp.w(i + 1)];
    breaks.push_back(breaks.back() + t);
    timing.insert(timing.end(), {grid[i].s, v, 0.5 * w0, (w1 - w0) / (6.0 * t)});
  }
  PiecewisePolynomial s_of_t(std::move(breaks), 1, 3, std::move(timing));
  return {compose_timing(path, s_of_t), std::move(s_of_t)};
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
  for (int k = 1; k < path.num_segments(); ++k) {
    if (!path_steps_at(path, k)) continue;
    std::ostringstream m;
    m << "path-min-time: the path's tangent or curvature steps at s = " << path.breaks()[k]
      << " (e.g. where a line meets an arc), so the acceleration would step there, an infinite jerk, unless the "
      << "motion stopped; jerk limits need a path with continuous q' and q'' (the quintic spline path), or give "
      << "none";
    throw InvalidInput(m.str());
  }
  const std::vector<GridPoint> grid =
      path_grid_at(path, limits, options, time_uniform_grid(path, fastest, options));
  const JerkLimitedTranscription nlp(grid, limits, options.robot, seed_on(grid, fastest));
  // MUMPS's diagonal scaling (optimise/nlp.h), as for the grid NLPs: the UR5 benchmark's stage 327 -> 239 ms
  // (median of 3), the same 33 iterations and duration.
  optimise::NlpOptions stage_options = nlp_options;
  stage_options.diagonal_scaling = true;
  JerkStage stage{true, optimise::solve_with_ipopt(nlp, stage_options), fastest.duration()};
  const Eigen::VectorXd& z = stage.solver.x;
  auto [q, timing] = timed_path(path, grid, nlp, z);
  std::vector<double> s, x;
  for (int i = 0; i < static_cast<int>(grid.size()); ++i) {
    s.push_back(grid[i].s);
    x.push_back(std::pow(z[nlp.v(i)], 2));
  }
  TimeOptimalPath result{std::move(q), std::move(timing), std::move(s), std::move(x), {}, fastest.friction_passes,
                         1.0, std::move(stage)};
  slow_down_to_limits(result, limits, options);
  return result;
}

TimeOptimalPath parameterise_path(const PiecewisePolynomial& path, const JointLimits& limits,
                                  const ParameterisationOptions& options, const optimise::NlpOptions& nlp) {
  TimeOptimalPath fastest = time_optimal_parameterisation(path, limits, options);
  if (limits.jerk.array().isFinite().any()) return jerk_limited_parameterisation(path, limits, options, fastest, nlp);
  slow_down_to_limits(fastest, limits, options);
  return fastest;
}

}  // namespace trajan
