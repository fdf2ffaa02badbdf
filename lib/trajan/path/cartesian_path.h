#pragma once

// A joint path that keeps the tool on a task-space curve (issue 21: G-code followed exactly): the tool tip along
// x(sigma), the quintic spline through the given points (joint_path on 3-vectors: sigma close to the arc length,
// exactly straight where the points are collinear), at a fixed orientation R, solved by inverse kinematics every
// `spacing` of sigma (seeded by the previous sample). q' and q'' come from the geometric Jacobian,
// J q' = [x'; 0] and J q'' = [x''; 0] - Jdot(q, q') q', and the samples are joined by quintic Hermite segments, so
// q(sigma) meets q, q' and q'' at every sample and the tool leaves the curve between samples only by the
// interpolation's error (fifth order in the spacing).

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/path/joint_path.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct CartesianPath {
  PiecewisePolynomial tool;    // x(sigma) of the tool tip [m], base frame
  PiecewisePolynomial joints;  // q(sigma), on the same sigma
};

// tool_length: the tip lies that far along the tool frame's z axis (G43). Six-joint robots only (a square
// Jacobian). Throws InvalidInput when IK misses a sample by more than 1e-9 m or the Jacobian is singular there.
// `ends`: the curve's tangent and curvature at its ends (joint_path's default without).
CartesianPath cartesian_path(const Robot& robot, const std::vector<Eigen::Vector3d>& points,
                             const Eigen::Matrix3d& rotation, double tool_length, const Eigen::VectorXd& seed,
                             double spacing, const PathEnds* ends = nullptr);

}  // namespace trajan
