#include "trajan/lie/se3_screw.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"

namespace trajan {

void se3_exp(const Twist& xi, Eigen::Matrix3d& rotation, Eigen::Vector3d& translation) {
  rotation = so3::exp(xi.angular);
  translation = so3::right_jacobian(xi.angular).transpose() * xi.linear;
}

Twist se3_log(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  Twist xi;
  xi.angular = so3::log(rotation);
  xi.linear = so3::right_jacobian(xi.angular).transpose().lu().solve(translation);
  return xi;
}

ScrewTrajectory ScrewTrajectory::through_poses(const std::vector<double>& times,
                                               const std::vector<Eigen::Vector3d>& positions,
                                               const std::vector<Eigen::Matrix3d>& rotations) {
  if (times.size() < 2 || positions.size() != times.size() || rotations.size() != times.size()) {
    throw InvalidInput("a screw trajectory needs at least two poses, each with a time, a position and a rotation");
  }
  ScrewTrajectory s;
  for (std::size_t k = 1; k < times.size(); ++k) {
    if (!(times[k] > times[k - 1])) {
      throw InvalidInput("poses[" + std::to_string(k) + "].t must be after poses[" + std::to_string(k - 1) + "].t");
    }
  }
  s.times_ = times;
  s.positions_ = positions;
  s.rotations_ = rotations;
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    // T_k^-1 T_k+1 = (R_k^T R_k+1, R_k^T (p_k+1 - p_k))
    s.twists_.push_back(se3_log(rotations[k].transpose() * rotations[k + 1],
                                rotations[k].transpose() * (positions[k + 1] - positions[k])));
  }
  return s;
}

ScrewTrajectory::Progress ScrewTrajectory::progress(double t) const {
  t = std::clamp(t, times_.front(), times_.back());
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const int k = std::min(static_cast<int>(it - times_.begin()) - 1, static_cast<int>(twists_.size()) - 1);
  const double T = times_[static_cast<std::size_t>(k) + 1] - times_[static_cast<std::size_t>(k)];
  const double u = (t - times_[static_cast<std::size_t>(k)]) / T;
  // 10 u^3 - 15 u^4 + 6 u^5 and its derivatives (rest to rest).
  return {k, u * u * u * (10.0 + u * (-15.0 + 6.0 * u)), 30.0 * u * u * (1.0 - u) * (1.0 - u) / T,
          60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (T * T)};
}

void ScrewTrajectory::pose(double t, Eigen::Matrix3d& rotation, Eigen::Vector3d& position) const {
  const Progress p = progress(t);
  const Twist& xi = twists_[static_cast<std::size_t>(p.segment)];
  Eigen::Matrix3d R;
  Eigen::Vector3d d;
  se3_exp({p.s * xi.linear, p.s * xi.angular}, R, d);
  rotation = rotations_[static_cast<std::size_t>(p.segment)] * R;
  position = positions_[static_cast<std::size_t>(p.segment)] + rotations_[static_cast<std::size_t>(p.segment)] * d;
}

Eigen::Vector3d ScrewTrajectory::linear_velocity(double t) const {
  // d/ds exp(s xi^) = exp(s xi^) xi^: the body twist is xi per unit s, so the origin moves at R(s) v sdot.
  const Progress p = progress(t);
  Eigen::Matrix3d R;
  Eigen::Vector3d position;
  pose(t, R, position);
  return R * twists_[static_cast<std::size_t>(p.segment)].linear * p.sd;
}

PoseSamples ScrewTrajectory::sample(double rate_hz) const {
  std::vector<double> t;
  for (long k = 0; times_.front() + k / rate_hz < times_.back(); ++k) t.push_back(times_.front() + k / rate_hz);
  t.push_back(times_.back());
  const int n = static_cast<int>(t.size());
  PoseSamples s{Eigen::Map<Eigen::VectorXd>(t.data(), n), Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 4),
                Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 3)};
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (int k = 0; k < n; ++k) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    pose(t[static_cast<std::size_t>(k)], R, p);
    s.position.row(k) = p.transpose();
    Eigen::Quaterniond q(R);
    if (k > 0 && q.dot(previous) < 0.0) q.coeffs() *= -1.0;  // sign continuous
    previous = q;
    s.quaternion.row(k) << q.w(), q.x(), q.y(), q.z();
    const Progress pr = progress(t[static_cast<std::size_t>(k)]);
    const Eigen::Vector3d& omega = twists_[static_cast<std::size_t>(pr.segment)].angular;
    s.body_velocity.row(k) = (pr.sd * omega).transpose();      // body angular velocity
    s.body_acceleration.row(k) = (pr.sdd * omega).transpose();  // and acceleration (fixed axis)
  }
  return s;
}

}  // namespace trajan
