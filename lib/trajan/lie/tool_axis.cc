#include "trajan/lie/tool_axis.h"

#include <Eigen/Geometry>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"

namespace trajan {

std::vector<Eigen::Matrix3d> tool_axis_frames(const std::vector<Eigen::Vector3d>& axes,
                                              const std::optional<Eigen::Matrix3d>& first_frame) {
  if (axes.empty()) throw InvalidInput("tool-axis frames need at least one axis");
  std::vector<Eigen::Matrix3d> frames;
  if (first_frame) {
    frames.push_back(*first_frame);
  } else {
    const Eigen::Vector3d z = axes.front(), x = so3::perpendicular_unit(z);
    Eigen::Matrix3d F;
    F << x, z.cross(x), z;
    frames.push_back(F);
  }
  for (std::size_t k = 0; k + 1 < axes.size(); ++k) {
    const std::optional<Eigen::Matrix3d> step = so3::smallest_rotation(axes[k], axes[k + 1]);
    if (!step) {
      throw InvalidInput("poses[" + std::to_string(k) + "] and poses[" + std::to_string(k + 1) +
                         "] have opposite tool axes: no unique path on the sphere between them; add a pose between");
    }
    frames.push_back(*step * frames.back());
  }
  return frames;
}

}  // namespace trajan
