#include "trajan/lie/frenet_frame.h"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "trajan/lie/so3.h"

namespace trajan {
namespace {

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

Eigen::Matrix3d rotation_of(const PoseSamples& s, Eigen::Index k) {
  return Eigen::Quaterniond(s.quaternion(k, 0), s.quaternion(k, 1), s.quaternion(k, 2), s.quaternion(k, 3))
      .toRotationMatrix();
}

TEST_CASE("Frenet frame of the twisted cubic (t, t^2, t^3): curvature and torsion in closed form, orthonormal, T "
          "along the velocity, the Darboux vector against differences", "[lie][frenet]") {
  // One cubic segment per coordinate, ascending powers: x = t, y = t^2, z = t^3 on [0.2, 1.2] (local time from 0.2).
  const double t0 = 0.2;
  const PiecewisePolynomial p({t0, t0 + 1.0}, 3, 3,
                              {t0, 1, 0, 0, t0 * t0, 2 * t0, 1, 0, t0 * t0 * t0, 3 * t0 * t0, 3 * t0, 1});
  std::vector<FrenetPoint> points;
  const PoseSamples s = frenet_samples(p, 200.0, &points);
  for (Eigen::Index k = 0; k < s.t.size(); ++k) {
    const double t = s.t[k];
    const double w = 9 * t * t * t * t + 9 * t * t + 1;
    INFO("t = " << t);
    CHECK_THAT(points[static_cast<std::size_t>(k)].curvature, WithinRel(2 * std::sqrt(w) / std::pow(1 + 4 * t * t + 9 * t * t * t * t, 1.5), 1e-9));
    CHECK_THAT(points[static_cast<std::size_t>(k)].torsion, WithinRel(3.0 / w, 1e-9));
    const Eigen::Matrix3d R = rotation_of(s, k);
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(R.determinant() > 0.0);
    CHECK((R.col(0) - Eigen::Vector3d(1, 2 * t, 3 * t * t).normalized()).norm() < 1e-12);
    if (k + 1 < s.t.size() && k > 0) {
      const Eigen::Vector3d omega = so3::log(rotation_of(s, k - 1).transpose() * rotation_of(s, k + 1)) / (s.t[k + 1] - s.t[k - 1]);
      CHECK((omega - s.body_velocity.row(k).transpose()).norm() < 1e-3 * std::max(1.0, omega.norm()));
    }
  }
}

TEST_CASE("Frenet frame on a straight line and from rest: the stated rule keeps it orthonormal and constant",
          "[lie][frenet]") {
  // x = 3 s^2 - 2 s^3 along the direction (1, 2, 0): a straight rest-to-rest move.
  const Eigen::Vector3d d = Eigen::Vector3d(1, 2, 0);
  std::vector<double> c;
  for (int i = 0; i < 3; ++i) {
    for (double coefficient : {0.0, 0.0, 3.0, -2.0}) c.push_back(coefficient * d[i]);
  }
  const PiecewisePolynomial p({0.0, 1.0}, 3, 3, c);
  std::vector<FrenetPoint> points;
  const PoseSamples s = frenet_samples(p, 100.0, &points);
  const Eigen::Matrix3d first = rotation_of(s, 0);
  for (Eigen::Index k = 0; k < s.t.size(); ++k) {
    const Eigen::Matrix3d R = rotation_of(s, k);
    INFO("t = " << s.t[k]);
    CHECK(points[static_cast<std::size_t>(k)].straight);
    CHECK((R.col(0) - d.normalized()).norm() < 1e-12);  // the tangent, also at rest at both ends
    CHECK((R - first).norm() < 1e-12);
    CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(s.body_velocity.row(k).norm() == 0.0);
  }
  // The rule at a straight start: N is the unit vector perpendicular to T closest to the base axis least aligned
  // with T (here z).
  CHECK((first.col(1) - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
}

}  // namespace
}  // namespace trajan
