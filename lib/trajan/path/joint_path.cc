#include "trajan/path/joint_path.h"

#include "trajan/core/error.h"
#include "trajan/profiles/quintic_spline.h"

namespace trajan {

PiecewisePolynomial joint_path(const std::vector<Eigen::VectorXd>& waypoints, const PathEnds* ends) {
  if (waypoints.size() < 2) throw InvalidInput("a path needs at least two waypoints");
  const int n = static_cast<int>(waypoints.front().size());
  Eigen::MatrixXd q(static_cast<int>(waypoints.size()), n);
  std::vector<double> knots{0.0};
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (waypoints[k].size() != n) {
      throw InvalidInput("path waypoint " + std::to_string(k) + " has " + std::to_string(waypoints[k].size()) +
                         " joints; waypoint 0 has " + std::to_string(n));
    }
    q.row(static_cast<int>(k)) = waypoints[k].transpose();
    if (k == 0) continue;
    const double chord = (waypoints[k] - waypoints[k - 1]).norm();
    if (!(chord > 0.0)) {
      throw InvalidInput("path waypoints " + std::to_string(k - 1) + " and " + std::to_string(k) +
                         " are equal: a path cannot stop in place");
    }
    knots.push_back(knots.back() + chord);
  }
  const std::size_t last = waypoints.size() - 1;
  const Eigen::VectorXd leave = (waypoints[1] - waypoints[0]).normalized();
  const Eigen::VectorXd arrive = (waypoints[last] - waypoints[last - 1]).normalized();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  if (ends != nullptr) {
    return quintic_spline(knots, q, SplineEnds::kClamped, ends->start_tangent, ends->start_curvature,
                          ends->end_tangent, ends->end_curvature);
  }
  return quintic_spline(knots, q, SplineEnds::kClamped, leave, zero, arrive, zero);
}

}  // namespace trajan
