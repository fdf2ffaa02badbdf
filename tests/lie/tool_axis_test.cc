#include "trajan/lie/tool_axis.h"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"
#include "trajan/lie/so3_trajectory.h"

namespace trajan {
namespace {

using Catch::Matchers::Contains;

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

TEST_CASE("tool-axis frames: orthonormal, z on every axis, no spin about the tool axis from pose to pose, and the "
          "SO(3) cubic through them carries the axis through every pose (200 random paths)", "[lie][tool-axis]") {
  std::mt19937 rng(55);
  for (int c = 0; c < 200; ++c) {
    const int poses = 2 + c % 6;
    std::vector<Eigen::Vector3d> axes{random_unit(rng)};
    std::vector<double> times{0.0};
    // Each next axis within 100 degrees of the previous one, as a five-axis program's would be.
    while (static_cast<int>(axes.size()) < poses) {
      const Eigen::Vector3d next = random_unit(rng);
      if (next.dot(axes.back()) < std::cos(100.0 * M_PI / 180.0)) continue;
      axes.push_back(next);
      times.push_back(times.back() + 0.5 + (rng() % 100) / 50.0);
    }
    std::ostringstream input;
    for (const auto& a : axes) input << a.transpose() << "; ";
    INFO(input.str());
    const std::vector<Eigen::Matrix3d> F = tool_axis_frames(axes, std::nullopt);
    REQUIRE(F.size() == axes.size());
    for (std::size_t k = 0; k < F.size(); ++k) {
      REQUIRE((F[k].transpose() * F[k] - Eigen::Matrix3d::Identity()).norm() < 1e-12);
      REQUIRE(F[k].determinant() > 0.0);
      REQUIRE((F[k].col(2) - axes[k]).norm() < 1e-12);
      if (k == 0) continue;
      // The step F_k F_{k-1}^T rotates about an axis perpendicular to both tool axes: no spin about them.
      const Eigen::Vector3d step = so3::log(F[k] * F[k - 1].transpose());
      REQUIRE(std::abs(step.dot(axes[k - 1])) < 1e-12);
      REQUIRE(std::abs(step.dot(axes[k])) < 1e-12);
    }
    const So3Trajectory R = So3Trajectory::cubic_through(times, F, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    for (std::size_t k = 0; k < F.size(); ++k) REQUIRE((R.rotation(times[k]).col(2) - axes[k]).norm() < 1e-9);
    // The axis moves continuously on the sphere: its velocity R (omega x e3) agrees on both sides of every via time.
    for (std::size_t k = 1; k + 1 < F.size(); ++k) {
      const auto axis_rate = [&](double t) {
        return Eigen::Vector3d(R.rotation(t) * R.body_velocity(t).cross(Eigen::Vector3d::UnitZ()));
      };
      REQUIRE((axis_rate(times[k] - 1e-9) - axis_rate(times[k] + 1e-9)).norm() < 1e-6);
    }
  }
}

TEST_CASE("tool-axis frames keep a given first frame and refuse opposite consecutive axes", "[lie][tool-axis]") {
  const Eigen::Matrix3d first = so3::exp(Eigen::Vector3d(0.3, -0.2, 0.5));
  const std::vector<Eigen::Vector3d> axes{first.col(2), Eigen::Vector3d::UnitX()};
  const std::vector<Eigen::Matrix3d> F = tool_axis_frames(axes, first);
  CHECK((F[0] - first).norm() == 0.0);
  CHECK((F[1].col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-12);
  // Without a first frame, the stated rule: x_0 = the unit vector perpendicular to z_0 nearest the least aligned
  // base axis.
  const std::vector<Eigen::Matrix3d> ruled = tool_axis_frames({Eigen::Vector3d(0, 0, -1)}, std::nullopt);
  CHECK((ruled[0].col(0) - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  CHECK_THROWS_WITH(tool_axis_frames({Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX()},
                                     std::nullopt),
                    Contains("poses[1] and poses[2] have opposite tool axes"));
}

}  // namespace
}  // namespace trajan
