#pragma once

// Orientation trajectories R(t) = R_k exp(r_k(t - t_k)) on each segment [t_k, t_k+1], with r_k a cubic: the notes'
// approximate minimum-angular-acceleration curve (Park & Ravani), extended from [0, 1] to any durations and through
// several orientations. The body angular velocity omega = A(r) rdot is continuous at every knot.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

class So3Trajectory {
 public:
  // Through rotations[k] at times[k] with body angular velocities omega[k] (one per knot). Per segment of duration T:
  // r(0) = 0, rdot(0) = omega_k, r(T) = log(R_k^T R_k+1), rdot(T) = A^-1(r(T)) omega_k+1.
  static So3Trajectory cubic(const std::vector<double>& times, const std::vector<Eigen::Matrix3d>& rotations,
                             const std::vector<Eigen::Vector3d>& omega);

  // The same with the via-point angular velocities chosen as the mean of the neighbouring segments' constant rates
  // log(R_k-1^T R_k) / T_k-1 and log(R_k^T R_k+1) / T_k (the SO(3) analogue of the notes' approach 2).
  static So3Trajectory cubic_through(const std::vector<double>& times, const std::vector<Eigen::Matrix3d>& rotations,
                                     const Eigen::Vector3d& omega_start, const Eigen::Vector3d& omega_end);

  double start_time() const { return r_.start_time(); }
  double end_time() const { return r_.end_time(); }
  Eigen::Matrix3d rotation(double t) const;
  Eigen::Vector3d body_velocity(double t) const;      // (R^T Rdot)^v [rad/s]
  Eigen::Vector3d body_acceleration(double t) const;  // d/dt of the above [rad/s^2]
  // r_k of each segment in its local time (it restarts from 0 at every knot, so it is not continuous).
  const PiecewisePolynomial& exponential_coordinates() const { return r_; }

 private:
  So3Trajectory(std::vector<Eigen::Matrix3d> segment_start, PiecewisePolynomial r)
      : segment_start_(std::move(segment_start)), r_(std::move(r)) {}
  std::vector<Eigen::Matrix3d> segment_start_;  // R_k
  PiecewisePolynomial r_;
};

}  // namespace trajan
