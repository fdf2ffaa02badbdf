#pragma once

// The rotation group SO(3) in exponential coordinates: r = omega theta (unit axis omega, angle theta), R = exp(r^).
// Every function is exact to rounding for all angles: series replace the closed forms near theta = 0, and log
// reads the axis from the symmetric part of R near theta = pi, where the skew part vanishes.

#include <Eigen/Core>
#include <optional>

namespace trajan::so3 {

// r^ with r^ x = r cross x (inline: the dynamics build one per body in every call).
inline Eigen::Matrix3d hat(const Eigen::Vector3d& r) {
  Eigen::Matrix3d m;
  m << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return m;
}
Eigen::Vector3d vee(const Eigen::Matrix3d& m);  // inverse of hat (the skew part of m)
Eigen::Matrix3d exp(const Eigen::Vector3d& r);  // Rodrigues' formula
// The rotation vector of R with angle in [0, pi] (at exactly pi either of the two opposite axes).
Eigen::Vector3d log(const Eigen::Matrix3d& R);

// The notes' A(r) = I + (cos|r| - 1)/|r|^2 r^ + (|r| - sin|r|)/|r|^3 r^2: the right Jacobian of exp, so that for
// R(t) = R0 exp(r(t)) the body angular velocity is omega = (R^T Rdot)^v = A(r) rdot (erratum 6).
Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& r);
// A(r)^-1 = I + r^/2 + (1/|r|^2 - (1 + cos|r|) / (2 |r| sin|r|)) r^2, defined for |r| < 2 pi.
Eigen::Matrix3d right_jacobian_inverse(const Eigen::Vector3d& r);
// d/dt A(r(t)) given r and rdot, so that the body angular acceleration is A(r) rddot + dA/dt rdot.
Eigen::Matrix3d right_jacobian_derivative(const Eigen::Vector3d& r, const Eigen::Vector3d& rdot);

// The unit vector perpendicular to the unit vector t closest to the base axis least aligned with t: a stated rule for
// completing a frame around one given axis.
Eigen::Vector3d perpendicular_unit(const Eigen::Vector3d& t);

// The smallest rotation taking unit vector a to unit vector b: about a x b by the angle between them (the identity
// when they coincide). Antipodal vectors have no unique one: std::nullopt.
std::optional<Eigen::Matrix3d> smallest_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace trajan::so3
