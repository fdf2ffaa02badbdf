#pragma once

// SE(3) by canonical coordinates (screw motion), beside the R^3 x SO(3) interpolation of se3_trajectory.h: between
// consecutive poses T_k and T_k+1 the pose is T_k exp(s xi_k^) with the twist xi_k = log(T_k^-1 T_k+1) = (v, omega)
// in T_k's body frame, and s(t) the 10-15-6 quintic over the segment (at rest at every pose). Each segment is then
// one screw: a rotation about a fixed axis combined with a translation along it, so a pure rotation about a fixed
// axis stays exactly that rotation (its origin moves on the circle), where R^3 x SO(3) moves the origin on the chord.

#include <Eigen/Core>
#include <vector>

#include "trajan/lie/se3_trajectory.h"

namespace trajan {

struct Twist {
  Eigen::Vector3d linear;   // v [m per unit s]
  Eigen::Vector3d angular;  // omega [rad per unit s]
};

// exp of the twist: rotation exp(omega^), translation V(omega) v with V(omega) = A(omega)^T (A the notes' right
// Jacobian of SO(3)), and its inverse.
void se3_exp(const Twist& xi, Eigen::Matrix3d& rotation, Eigen::Vector3d& translation);
Twist se3_log(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation);

class ScrewTrajectory {
 public:
  // Throws InvalidInput unless the times increase and the three lists have the same length (at least two).
  static ScrewTrajectory through_poses(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& positions,
                                       const std::vector<Eigen::Matrix3d>& rotations);

  // Pose at t (clamped to the start and end), and the tool origin's velocity in the base frame.
  void pose(double t, Eigen::Matrix3d& rotation, Eigen::Vector3d& position) const;
  Eigen::Vector3d linear_velocity(double t) const;

  PoseSamples sample(double rate_hz) const;
  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }

 private:
  struct Progress {
    int segment;
    double s, sd, sdd;  // the quintic's value and derivatives [1, 1/s, 1/s^2]
  };
  Progress progress(double t) const;

  std::vector<double> times_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<Twist> twists_;
};

}  // namespace trajan
