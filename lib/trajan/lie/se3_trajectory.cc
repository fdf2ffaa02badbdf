#include "trajan/lie/se3_trajectory.h"

#include <Eigen/Geometry>

#include "trajan/core/error.h"
#include "trajan/profiles/cubic_spline.h"
#include "trajan/profiles/quintic_spline.h"

namespace trajan {

Se3Trajectory Se3Trajectory::through_poses(const std::vector<double>& times,
                                           const std::vector<Eigen::Vector3d>& positions,
                                           const std::vector<Eigen::Matrix3d>& rotations,
                                           PositionInterpolation interpolation) {
  if (positions.size() != rotations.size()) throw InvalidInput("every pose needs a position and an orientation");
  Eigen::MatrixXd p(static_cast<int>(positions.size()), 3);
  for (std::size_t k = 0; k < positions.size(); ++k) p.row(static_cast<int>(k)) = positions[k].transpose();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  PiecewisePolynomial position =
      interpolation == PositionInterpolation::kCubic
          ? cubic_spline_continuous_acceleration(times, p, SplineEnds::kClamped, zero, zero)
          : quintic_spline(times, p, SplineEnds::kClamped, zero, zero, zero, zero);
  return {std::move(position), So3Trajectory::cubic_through(times, rotations, Eigen::Vector3d::Zero(),
                                                            Eigen::Vector3d::Zero())};
}

PoseSamples Se3Trajectory::sample(double rate_hz) const {
  const TrajectorySamples xyz = position.sample(rate_hz);
  const int n = static_cast<int>(xyz.t.size());
  PoseSamples s{xyz.t, xyz.derivative[0], Eigen::MatrixXd(n, 4), Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 3)};
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (int k = 0; k < n; ++k) {
    Eigen::Quaterniond q(orientation.rotation(xyz.t[k]));
    if ((k == 0 && q.w() < 0.0) || (k > 0 && q.coeffs().dot(previous.coeffs()) < 0.0)) q.coeffs() = -q.coeffs();
    previous = q;
    s.quaternion.row(k) << q.w(), q.x(), q.y(), q.z();
    s.body_velocity.row(k) = orientation.body_velocity(xyz.t[k]).transpose();
    s.body_acceleration.row(k) = orientation.body_acceleration(xyz.t[k]).transpose();
  }
  return s;
}

}  // namespace trajan
