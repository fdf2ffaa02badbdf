#pragma once

// Seeded random linear-circular paths shared by the profile and path tests.

#include <Eigen/Core>
#include <random>

namespace trajan::test {

// A random path: 3 to 8 points uniform in [-1, 1]^axes, per-axis velocity and acceleration limits in [0.3, 3].
struct RandomPath {
  Eigen::MatrixXd points;
  Eigen::VectorXd velocity, acceleration;
};
inline RandomPath random_path(std::mt19937& rng, int axes) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), limit(0.3, 3.0);
  RandomPath r{Eigen::MatrixXd(3 + static_cast<int>(rng() % 6), axes), Eigen::VectorXd(axes), Eigen::VectorXd(axes)};
  for (int k = 0; k < r.points.rows(); ++k)
    for (int i = 0; i < axes; ++i) r.points(k, i) = u(rng);
  for (int i = 0; i < axes; ++i) {
    r.velocity[i] = limit(rng);
    r.acceleration[i] = limit(rng);
  }
  return r;
}

}  // namespace trajan::test
