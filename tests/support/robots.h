#pragma once

// The shipped robots, loaded for tests, and random joint states.

#include <random>
#include <string>

#include "trajan/io/robot_file.h"

namespace trajan::test {

inline Robot load_shipped_robot(const std::string& name) {
  return io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/" + name);
}

inline Eigen::VectorXd random_vector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

// The two-link arm with drives: torque limits 25 and 8 N m, viscous 0.5 and Coulomb 0.3 friction on both joints.
inline Robot twolink_with_drives() {
  Robot r = load_shipped_robot("twolink.yaml");
  r.links[0].torque_limit = 25.0;
  r.links[1].torque_limit = 8.0;
  for (Link& l : r.links) l.viscous = 0.5, l.coulomb = 0.3;
  return r;
}

// The robot with friction and armature removed (a conservative rigid-body system).
inline Robot rigid(Robot robot) {
  for (Link& l : robot.links) l.viscous = l.coulomb = l.armature = 0.0;
  return robot;
}

}  // namespace trajan::test
