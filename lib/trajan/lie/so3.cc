#include "trajan/lie/so3.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace trajan::so3 {
namespace {

// Below this angle the closed forms of alpha, beta, their derivatives and gamma lose digits to cancellation; their
// series, truncated past rounding, take over.
constexpr double kSeriesAngle = 0.1;
// sin t / t and t / sin t have no cancellation: the closed forms serve down to where t itself is negligible.
constexpr double kTinyAngle = 1e-4;

struct Coefficients {
  double alpha;        // (cos t - 1) / t^2
  double beta;         // (t - sin t) / t^3
  double dalpha_by_t;  // alpha'(t) / t
  double dbeta_by_t;   // beta'(t) / t
};

Coefficients coefficients(double t) {
  const double t2 = t * t;
  if (t < kSeriesAngle) {
    const double t4 = t2 * t2, t6 = t4 * t2, t8 = t4 * t4;
    return {-0.5 + t2 / 24.0 - t4 / 720.0 + t6 / 40320.0 - t8 / 3628800.0,
            1.0 / 6.0 - t2 / 120.0 + t4 / 5040.0 - t6 / 362880.0 + t8 / 39916800.0,
            1.0 / 12.0 - t2 / 180.0 + t4 / 6720.0 - t6 / 453600.0,
            -1.0 / 60.0 + t2 / 1260.0 - t4 / 60480.0 + t6 / 4989600.0};
  }
  const double s = std::sin(t), c = std::cos(t);
  return {(c - 1.0) / t2, (t - s) / (t2 * t), (-t * s - 2.0 * (c - 1.0)) / (t2 * t2),
          ((1.0 - c) * t - 3.0 * (t - s)) / (t2 * t2 * t)};
}

}  // namespace

Eigen::Vector3d vee(const Eigen::Matrix3d& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

Eigen::Matrix3d exp(const Eigen::Vector3d& r) {
  const double t = r.norm();
  const Coefficients k = coefficients(t);
  const double a = t < kTinyAngle ? 1.0 - t * t / 6.0 : std::sin(t) / t;
  const Eigen::Matrix3d h = hat(r);
  return Eigen::Matrix3d::Identity() + a * h - k.alpha * h * h;  // (1 - cos t) / t^2 = -alpha
}

Eigen::Vector3d log(const Eigen::Matrix3d& R) {
  const Eigen::Vector3d skew = vee(R);  // sin(theta) omega
  const double s = skew.norm();
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double theta = std::atan2(s, c);
  if (c > -0.99) {
    // theta / sin(theta), by its series near 0.
    const double ratio = theta < kTinyAngle ? 1.0 + theta * theta / 6.0 : theta / s;
    return ratio * skew;
  }
  // Near pi: (R + R^T)/2 = I + (1 - cos theta)(omega omega^T - I), so omega omega^T is read off the symmetric part;
  // its largest diagonal entry gives the best-conditioned column; the skew part fixes the sign.
  const Eigen::Matrix3d outer = (0.5 * (R + R.transpose()) - Eigen::Matrix3d::Identity()) / (1.0 - c) +
                                Eigen::Matrix3d::Identity();
  int j = 0;
  outer.diagonal().maxCoeff(&j);
  Eigen::Vector3d axis = outer.col(j) / std::sqrt(std::max(outer(j, j), 0.0));
  axis.normalize();
  if (axis.dot(skew) < 0.0) axis = -axis;
  return theta * axis;
}

Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& r) {
  const Coefficients k = coefficients(r.norm());
  const Eigen::Matrix3d h = hat(r);
  return Eigen::Matrix3d::Identity() + k.alpha * h + k.beta * h * h;
}

Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& r) {
  const double t = r.norm();
  const double gamma = t < kSeriesAngle
                           ? 1.0 / 12.0 + t * t / 720.0 + std::pow(t, 4) / 30240.0 + std::pow(t, 6) / 1209600.0
                           : 1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  const Eigen::Matrix3d h = hat(r);
  return Eigen::Matrix3d::Identity() + 0.5 * h + gamma * h * h;
}

Eigen::Matrix3d right_jacobian_derivative(const Eigen::Vector3d& r, const Eigen::Vector3d& rdot) {
  // d/dt [I + alpha r^ + beta r^2], with d|r|/dt = r . rdot / |r|, so alpha' d|r|/dt = (alpha'/|r|) r . rdot.
  const Coefficients k = coefficients(r.norm());
  const double rate = r.dot(rdot);
  const Eigen::Matrix3d h = hat(r), hd = hat(rdot);
  return k.dalpha_by_t * rate * h + k.alpha * hd + k.dbeta_by_t * rate * h * h + k.beta * (hd * h + h * hd);
}

Eigen::Vector3d perpendicular_unit(const Eigen::Vector3d& t) {
  Eigen::Index axis;
  t.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  return (e - e.dot(t) * t).normalized();
}

std::optional<Eigen::Matrix3d> smallest_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d n = a.cross(b);
  const double angle = std::atan2(n.norm(), a.dot(b));
  if (angle > M_PI - 1e-9) return std::nullopt;
  return n.norm() > 0.0 ? exp(n.normalized() * angle) : Eigen::Matrix3d::Identity();
}

}  // namespace trajan::so3
