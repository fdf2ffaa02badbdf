#pragma once

// Tool-axis (five-axis) orientation, the notes' submanifold SE(3)/R(o, z): only the direction of the tool axis z is
// prescribed at each pose, a path on the unit sphere; the rotation about it is free, and IK (`trajan ik
// --axis-only`) uses that freedom.
//
// The frames through the axes are fixed by parallel transport: F_0 = [x_0, z_0 x x_0, z_0] with x_0 the first pose's
// own x axis when a quaternion gives it, else so3::perpendicular_unit(z_0); F_{k+1} = Rot(z_k -> z_{k+1}) F_k, the
// smallest rotation taking one axis to the next (about z_k x z_{k+1}, so the frames gain no spin about the tool axis
// from pose to pose). The SO(3) cubic through these frames then carries the axis smoothly along the sphere,
// z(t) = R(t) e_3 passing z_k at t_k with continuous angular velocity. Consecutive antipodal axes have no smallest
// rotation and are refused.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace trajan {

// axes: unit vectors (at least one). Throws InvalidInput naming the pair of poses whose axes are antipodal.
std::vector<Eigen::Matrix3d> tool_axis_frames(const std::vector<Eigen::Vector3d>& axes,
                                              const std::optional<Eigen::Matrix3d>& first_frame);

}  // namespace trajan
