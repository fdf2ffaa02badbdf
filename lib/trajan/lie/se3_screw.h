#pragma once

// SE(3) by canonical coordinates (screw motion), beside the R^3 x SO(3) interpolation of se3_trajectory.h, the SE(3)
// analogue of the notes' SO(3) cubic: between consecutive poses T_k and T_k+1 the pose is T(t) = T_k exp(xi(t)^),
// xi = (v, omega) in T_k's body frame, cubic in t with
//   xi(t_k) = 0, xi(t_k+1) = log(T_k^-1 T_k+1), xi'(t_k) = V_k, xi'(t_k+1) = J_r(xi(t_k+1))^-1 V_k+1,
// where V = (T^-1 Tdot)^v = J_r(xi) xi' is the body twist and J_r the right Jacobian of SE(3). So the body twist is
// continuous through every via pose. Via twists are the mean of the neighbouring segments' constant rates
// log(T_k-1^-1 T_k) / T_k-1 and log(T_k^-1 T_k+1) / T_k (as the SO(3) cubic's); the ends are at rest.
// A motion whose segments all share one screw axis (a rotation about a fixed axis, a translation along it) stays on
// it exactly (the origin moves on the circle), where R^3 x SO(3) moves it on the chord.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/lie/se3_trajectory.h"

namespace trajan {

using Vector6d = Eigen::Matrix<double, 6, 1>;  // a twist (v, omega): linear [m/s], angular [rad/s]
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// exp of the twist: rotation exp(omega^), translation A(omega)^T v (A the notes' right Jacobian of SO(3)); and log.
void se3_exp(const Vector6d& xi, Eigen::Matrix3d& rotation, Eigen::Vector3d& translation);
Vector6d se3_log(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

// ad_xi = [omega^ v^; 0 omega^], so that ad_xi eta is the Lie bracket [xi, eta].
Matrix6d se3_ad(const Vector6d& xi);
// J_r(xi) = sum_n (-ad_xi)^n / (n + 1)!, in closed form through ad^4 (the minimal polynomial of ad_xi is
// x (x^2 + |omega|^2)^2; coefficients of Barfoot, State Estimation for Robotics (7.86), series near |omega| = 0).
Matrix6d se3_right_jacobian(const Vector6d& xi);
// d/dt J_r(xi(t)) given xi and xi'.
Matrix6d se3_right_jacobian_derivative(const Vector6d& xi, const Vector6d& xi_rate);

class ScrewTrajectory {
 public:
  // Through the poses with the body twists V_k (one per pose). Throws InvalidInput unless the times increase and the
  // lists have the same length (at least two).
  static ScrewTrajectory cubic(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& positions,
                               const std::vector<Eigen::Matrix3d>& rotations, const std::vector<Vector6d>& twists);
  // The same with averaged via twists, at rest at both ends.
  static ScrewTrajectory cubic_through(const std::vector<double>& times,
                                       const std::vector<Eigen::Vector3d>& positions,
                                       const std::vector<Eigen::Matrix3d>& rotations);

  // Pose at t (clamped to the start and end); the body twist V and its rate; the tool origin's velocity in the
  // base frame, R v.
  void pose(double t, Eigen::Matrix3d& rotation, Eigen::Vector3d& position) const;
  Vector6d body_twist(double t) const;
  Vector6d body_twist_rate(double t) const;
  Eigen::Vector3d linear_velocity(double t) const;

  PoseSamples sample(double rate_hz) const;
  double start_time() const { return xi_.start_time(); }
  double end_time() const { return xi_.end_time(); }

 private:
  ScrewTrajectory(std::vector<Eigen::Vector3d> positions, std::vector<Eigen::Matrix3d> rotations,
                  PiecewisePolynomial xi)
      : positions_(std::move(positions)), rotations_(std::move(rotations)), xi_(std::move(xi)) {}

  std::vector<Eigen::Vector3d> positions_;  // T_k of each segment's start
  std::vector<Eigen::Matrix3d> rotations_;
  PiecewisePolynomial xi_;  // 6 "joints": v then omega, per segment from 0
};

}  // namespace trajan
