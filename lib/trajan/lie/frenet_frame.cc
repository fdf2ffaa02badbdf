#include "trajan/lie/frenet_frame.h"

#include <Eigen/Geometry>
#include <cmath>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"

namespace trajan {

PoseSamples frenet_samples(const PiecewisePolynomial& position, double rate_hz, std::vector<FrenetPoint>* points) {
  if (position.num_joints() != 3) throw InvalidInput("a Frenet frame needs a 3-D position path");
  const TrajectorySamples s = position.sample(rate_hz);
  const int n = static_cast<int>(s.t.size());
  const Eigen::MatrixXd &p = s.derivative[0], &v = s.derivative[1], &a = s.derivative[2], &j = s.derivative[3];
  const double peak_speed = v.rowwise().norm().maxCoeff();
  const double scale = std::max(1e-12, (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm());
  PoseSamples out{s.t, p, Eigen::MatrixXd(n, 4), Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 3)};
  if (points) points->assign(static_cast<std::size_t>(n), {});
  Eigen::Vector3d previous_normal = Eigen::Vector3d::Zero();
  Eigen::Quaterniond previous_q = Eigen::Quaterniond::Identity();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d pd = v.row(k).transpose(), pdd = a.row(k).transpose(), pddd = j.row(k).transpose();
    const double speed = pd.norm();
    Eigen::Vector3d tangent;
    const bool at_rest = !(speed > 1e-12 * std::max(peak_speed, 1e-300));
    if (!at_rest) {
      tangent = pd / speed;
    } else {
      // At rest: the direction the path leaves in (or arrived from, at the end).
      int other = k + 1 < n ? k + 1 : k - 1;
      while (other + 1 < n && other > 0 && (p.row(other) - p.row(k)).norm() < 1e-15 * scale) other += k + 1 < n ? 1 : -1;
      tangent = (k + 1 < n ? 1.0 : -1.0) * (p.row(other) - p.row(k)).transpose();
      tangent = tangent.norm() > 0.0 ? Eigen::Vector3d(tangent.normalized()) : Eigen::Vector3d::UnitX();
    }
    const Eigen::Vector3d cross = pd.cross(pdd);
    const bool straight = at_rest || !(cross.norm() > 1e-9 * std::pow(speed, 3) / scale);
    Eigen::Vector3d normal;
    FrenetPoint point;
    if (!straight) {
      const Eigen::Vector3d binormal = cross.normalized();
      normal = binormal.cross(tangent);
      point.curvature = cross.norm() / std::pow(speed, 3);
      point.torsion = cross.dot(pddd) / cross.squaredNorm();
    } else {
      normal = previous_normal - previous_normal.dot(tangent) * tangent;
      normal = normal.norm() > 1e-6 ? Eigen::Vector3d(normal.normalized()) : so3::perpendicular_unit(tangent);
      point.straight = true;
    }
    previous_normal = normal;
    Eigen::Matrix3d R;
    R << tangent, normal, tangent.cross(normal);
    Eigen::Quaterniond q(R);
    if (k > 0 && q.dot(previous_q) < 0.0) q.coeffs() *= -1.0;
    previous_q = q;
    out.quaternion.row(k) << q.w(), q.x(), q.y(), q.z();
    out.body_velocity.row(k) << speed * point.torsion, 0.0, speed * point.curvature;  // the Darboux vector
    if (points) (*points)[static_cast<std::size_t>(k)] = point;
  }
  for (int k = 0; k < n; ++k) {
    const int a0 = std::max(0, k - 1), b0 = std::min(n - 1, k + 1);
    out.body_acceleration.row(k) =
        b0 > a0 ? Eigen::RowVector3d((out.body_velocity.row(b0) - out.body_velocity.row(a0)) / (s.t[b0] - s.t[a0]))
                : Eigen::RowVector3d::Zero();
  }
  return out;
}

}  // namespace trajan
