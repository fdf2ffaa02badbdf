#include "trajan/lie/se3_screw.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"
#include "trajan/profiles/cubic.h"

namespace trajan {
namespace {

// Below this |omega| the closed-form coefficients lose digits to cancellation; their series (to |omega|^10) are
// exact to rounding there.
constexpr double kSeriesBelow = 0.5;

// c_1 .. c_4 of J_l(xi) = I + c1 ad + c2 ad^2 + c3 ad^3 + c4 ad^4 (Barfoot (7.86)), and d_n = c_n'(phi) / phi, which
// the time derivative needs (phi' = omega . omega' / phi).
struct Coefficients {
  std::array<double, 5> c{1.0, 0.0, 0.0, 0.0, 0.0};
  std::array<double, 5> d{0.0, 0.0, 0.0, 0.0, 0.0};
};

Coefficients coefficients(double phi) {
  Coefficients k;
  const double p2 = phi * phi;
  if (phi < kSeriesBelow) {
    const double p4 = p2 * p2, p6 = p4 * p2, p8 = p4 * p4, p10 = p8 * p2;
    k.c[1] = 0.5 - p4 / 720 + p6 / 20160 - p8 / 1209600 + p10 / 119750400;
    k.c[2] = 1.0 / 6 - p4 / 5040 + p6 / 181440 - p8 / 13305600 + p10 / 1556755200;
    k.c[3] = 1.0 / 24 - p2 / 360 + p4 / 13440 - p6 / 907200 + p8 / 95800320 - p10 / 14529715200;
    k.c[4] = 1.0 / 120 - p2 / 2520 + p4 / 120960 - p6 / 9979200 + p8 / 1245404160 - p10 / 217945728000;
    k.d[3] = -1.0 / 180 + p2 / 3360 - p4 / 151200 + p6 / 11975040 - p8 / 1452971520;
    k.d[4] = -1.0 / 1260 + p2 / 30240 - p4 / 1663200 + p6 / 155675520 - p8 / 21794572800;
  } else {
    const double s = std::sin(phi), c = std::cos(phi);
    k.c[1] = (4 - phi * s - 4 * c) / (2 * p2);
    k.c[2] = (4 * phi - 5 * s + phi * c) / (2 * p2 * phi);
    k.c[3] = (2 - phi * s - 2 * c) / (2 * p2 * p2);
    k.c[4] = (2 * phi - 3 * s + phi * c) / (2 * p2 * p2 * phi);
    k.d[3] = (-p2 * c + 5 * phi * s + 8 * c - 8) / (2 * p2 * p2 * p2);
    k.d[4] = (-p2 * s - 7 * phi * c - 8 * phi + 15 * s) / (2 * p2 * p2 * p2 * phi);
  }
  k.d[1] = p2 * k.d[3];  // the closed forms share numerators: c1' / phi = phi^2 c3' / phi, likewise c2 and c4
  k.d[2] = p2 * k.d[4];
  return k;
}

void check_lists(const std::vector<double>& times, std::size_t positions, std::size_t rotations, std::size_t twists) {
  if (times.size() < 2 || positions != times.size() || rotations != times.size() || twists != times.size()) {
    throw InvalidInput("a screw trajectory needs at least two poses, each with a time, a position and a rotation");
  }
  for (std::size_t k = 1; k < times.size(); ++k) {
    if (!(times[k] > times[k - 1])) {
      throw InvalidInput("poses[" + std::to_string(k) + "].t must be after poses[" + std::to_string(k - 1) + "].t");
    }
  }
}

// log(T_k^-1 T_k+1) = log(R_k^T R_k+1, R_k^T (p_k+1 - p_k)).
Vector6d relative_twist(const std::vector<Eigen::Vector3d>& p, const std::vector<Eigen::Matrix3d>& R, std::size_t k) {
  return se3_log(R[k].transpose() * R[k + 1], R[k].transpose() * (p[k + 1] - p[k]));
}

}  // namespace

void se3_exp(const Vector6d& xi, Eigen::Matrix3d& rotation, Eigen::Vector3d& translation) {
  rotation = so3::exp(xi.tail<3>());
  translation = so3::right_jacobian(xi.tail<3>()).transpose() * xi.head<3>();
}

Vector6d se3_log(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  Vector6d xi;
  xi.tail<3>() = so3::log(rotation);
  xi.head<3>() = so3::right_jacobian(xi.tail<3>()).transpose().lu().solve(translation);
  return xi;
}

Matrix6d se3_ad(const Vector6d& xi) {
  Matrix6d ad = Matrix6d::Zero();
  ad.topLeftCorner<3, 3>() = ad.bottomRightCorner<3, 3>() = so3::hat(xi.tail<3>());
  ad.topRightCorner<3, 3>() = so3::hat(xi.head<3>());
  return ad;
}

// J_r(xi) = J_l(-xi): the odd powers of ad change sign.
Matrix6d se3_right_jacobian(const Vector6d& xi) {
  const Coefficients k = coefficients(xi.tail<3>().norm());
  const Matrix6d ad = -se3_ad(xi);
  Matrix6d power = Matrix6d::Identity(), J = Matrix6d::Identity();
  for (int n = 1; n <= 4; ++n) {
    power = power * ad;
    J += k.c[static_cast<std::size_t>(n)] * power;
  }
  return J;
}

Matrix6d se3_right_jacobian_derivative(const Vector6d& xi, const Vector6d& xi_rate) {
  const Coefficients k = coefficients(xi.tail<3>().norm());
  const double phi_phi_rate = xi.tail<3>().dot(xi_rate.tail<3>());  // phi phi'
  const Matrix6d ad = -se3_ad(xi), ad_rate = -se3_ad(xi_rate);
  // d/dt ad^n = sum_m ad^m ad' ad^(n-1-m), built up with the powers: D_n = D_{n-1} ad + ad^(n-1) ad'.
  Matrix6d power = Matrix6d::Identity(), power_rate = Matrix6d::Zero(), dJ = Matrix6d::Zero();
  for (int n = 1; n <= 4; ++n) {
    power_rate = power_rate * ad + power * ad_rate;
    power = power * ad;
    dJ += k.c[static_cast<std::size_t>(n)] * power_rate + k.d[static_cast<std::size_t>(n)] * phi_phi_rate * power;
  }
  return dJ;
}

ScrewTrajectory ScrewTrajectory::cubic(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& positions,
                                       const std::vector<Eigen::Matrix3d>& rotations,
                                       const std::vector<Vector6d>& twists) {
  check_lists(times, positions.size(), rotations.size(), twists.size());
  std::vector<double> coefficients;
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const double T = times[k + 1] - times[k];
    const Vector6d end = relative_twist(positions, rotations, k);
    const Vector6d end_rate = se3_right_jacobian(end).lu().solve(twists[k + 1]);
    for (int i = 0; i < 6; ++i) {
      const auto c = cubic_coefficients(0.0, end[i], twists[k][i], end_rate[i], T);
      coefficients.insert(coefficients.end(), c.begin(), c.end());
    }
  }
  return ScrewTrajectory(std::vector<Eigen::Vector3d>(positions.begin(), positions.end() - 1),
                         std::vector<Eigen::Matrix3d>(rotations.begin(), rotations.end() - 1),
                         PiecewisePolynomial(times, 6, 3, std::move(coefficients)));
}

ScrewTrajectory ScrewTrajectory::cubic_through(const std::vector<double>& times,
                                               const std::vector<Eigen::Vector3d>& positions,
                                               const std::vector<Eigen::Matrix3d>& rotations) {
  check_lists(times, positions.size(), rotations.size(), times.size());
  std::vector<Vector6d> twists(times.size(), Vector6d::Zero());
  for (std::size_t k = 1; k + 1 < times.size(); ++k) {
    twists[k] = 0.5 * (relative_twist(positions, rotations, k - 1) / (times[k] - times[k - 1]) +
                       relative_twist(positions, rotations, k) / (times[k + 1] - times[k]));
  }
  return cubic(times, positions, rotations, twists);
}

void ScrewTrajectory::pose(double t, Eigen::Matrix3d& rotation, Eigen::Vector3d& position) const {
  t = std::clamp(t, start_time(), end_time());
  const int k = xi_.segment_index(t);
  Eigen::Matrix3d R;
  Eigen::Vector3d d;
  se3_exp(xi_.derivative_on_segment(k, t, 0), R, d);
  const std::size_t s = static_cast<std::size_t>(k);
  rotation = rotations_[s] * R;
  position = positions_[s] + rotations_[s] * d;
}

Vector6d ScrewTrajectory::body_twist(double t) const {
  t = std::clamp(t, start_time(), end_time());
  const int k = xi_.segment_index(t);
  return se3_right_jacobian(xi_.derivative_on_segment(k, t, 0)) * xi_.derivative_on_segment(k, t, 1);
}

Vector6d ScrewTrajectory::body_twist_rate(double t) const {
  t = std::clamp(t, start_time(), end_time());
  const int k = xi_.segment_index(t);
  const Vector6d xi = xi_.derivative_on_segment(k, t, 0), rate = xi_.derivative_on_segment(k, t, 1);
  return se3_right_jacobian(xi) * xi_.derivative_on_segment(k, t, 2) + se3_right_jacobian_derivative(xi, rate) * rate;
}

Eigen::Vector3d ScrewTrajectory::linear_velocity(double t) const {
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  pose(t, R, p);
  return R * body_twist(t).head<3>();
}

PoseSamples ScrewTrajectory::sample(double rate_hz) const {
  const Eigen::VectorXd t = xi_.sample(rate_hz).t;
  const Eigen::Index n = t.size();
  PoseSamples s{t, Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 4), Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 3)};
  Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    pose(t[k], R, p);
    s.position.row(k) = p.transpose();
    Eigen::Quaterniond q(R);
    if (k > 0 && q.dot(previous) < 0.0) q.coeffs() *= -1.0;  // sign continuous
    previous = q;
    s.quaternion.row(k) << q.w(), q.x(), q.y(), q.z();
    s.body_velocity.row(k) = body_twist(t[k]).tail<3>().transpose();
    s.body_acceleration.row(k) = body_twist_rate(t[k]).tail<3>().transpose();
  }
  return s;
}

}  // namespace trajan
