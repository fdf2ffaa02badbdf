#include "trajan/path/problem_path.h"

#include "trajan/core/error.h"
#include "trajan/path/jerk_limited_parameterisation.h"
#include "trajan/path/joint_path.h"
#include "trajan/path/linear_circular_path.h"

namespace trajan {

TimeOptimalPath path_min_time(const Problem& problem, const Robot* robot, int grid_intervals) {
  std::vector<Eigen::VectorXd> points;
  for (std::size_t k = 0; k < problem.waypoints.size(); ++k) {
    const Waypoint& w = problem.waypoints[k];
    if (w.t || w.qd || w.qdd) {
      throw InvalidInput("waypoints[" + std::to_string(k) + "]: path-min-time follows the path from rest to rest and " +
                         "chooses the timing itself: give no t, qd or qdd");
    }
    points.push_back(w.q);
  }
  ParameterisationOptions options;
  options.grid_intervals = grid_intervals;
  options.robot = robot;
  const PiecewisePolynomial path =
      problem.profile == "linear-circular"
          ? polynomial_path(LinearCircularPath(problem.positions(), {.radius = problem.blend_radius,
                                                                      .deviation = problem.blend_deviation}))
          : joint_path(points);
  return parameterise_path(path, problem.limits, options);
}

}  // namespace trajan
