#pragma once

// Pose trajectories on SE(3) taken as R^3 x SO(3) (the notes' first approach): the position by a multipoint cubic or
// quintic in R^3, the orientation by the SO(3) cubic, both through the same knot times.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/lie/so3_trajectory.h"

namespace trajan {

enum class PositionInterpolation { kCubic, kQuintic };

// Samples in the orientation CSV layout of DESIGN.md.
struct PoseSamples {
  Eigen::VectorXd t;              // [s]
  Eigen::MatrixXd position;       // n x 3 [m]
  Eigen::MatrixXd quaternion;     // n x 4, w first, sign kept continuous from one sample to the next
  Eigen::MatrixXd body_velocity;  // n x 3 [rad/s]
  Eigen::MatrixXd body_acceleration;  // n x 3 [rad/s^2]
};

struct Se3Trajectory {
  PiecewisePolynomial position;  // 3 "joints": x, y, z
  So3Trajectory orientation;

  // Through the poses at the given times, starting and ending at rest (position cubic: continuous acceleration;
  // quintic: continuous to the fourth derivative; orientation: SO(3) cubic with averaged via velocities).
  static Se3Trajectory through_poses(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& positions,
                                     const std::vector<Eigen::Matrix3d>& rotations, PositionInterpolation position);

  PoseSamples sample(double rate_hz) const;
};

}  // namespace trajan
