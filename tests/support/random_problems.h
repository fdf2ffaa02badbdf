#pragma once

// Seeded random via-point problems shared by the optimiser tests: joints x (vias + 2) waypoints uniform in [-2, 2],
// per-joint limits V 2, A 4, J 20, each scaled by a factor in [0.7, 1.3]; and a description to print beside a failure.

#include <Eigen/Core>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "trajan/profiles/problem.h"

namespace trajan::test {

inline Problem problem_through(const std::vector<Eigen::VectorXd>& q, double vmax, double amax, double jmax) {
  Problem p;
  const int n = static_cast<int>(q.front().size());
  p.limits.velocity = Eigen::VectorXd::Constant(n, vmax);
  p.limits.acceleration = Eigen::VectorXd::Constant(n, amax);
  p.limits.jerk = Eigen::VectorXd::Constant(n, jmax);
  for (const Eigen::VectorXd& qk : q) p.waypoints.push_back({qk, std::nullopt, std::nullopt, std::nullopt});
  return p;
}

inline Problem random_via_problem(int joints, int vias, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0), scale(0.7, 1.3);
  std::vector<Eigen::VectorXd> q;
  for (int k = 0; k < vias + 2; ++k) q.push_back(Eigen::VectorXd::NullaryExpr(joints, [&] { return u(rng); }));
  Problem p = problem_through(q, 2.0, 4.0, 20.0);
  for (int i = 0; i < joints; ++i) {
    p.limits.velocity[i] *= scale(rng);
    p.limits.acceleration[i] *= scale(rng);
    p.limits.jerk[i] *= scale(rng);
  }
  return p;
}

inline std::string describe(const Problem& p) {
  std::ostringstream m;
  m.precision(12);
  for (const Waypoint& w : p.waypoints) m << "[" << w.q.transpose() << "] ";
  m << "v " << p.limits.velocity.transpose() << " a " << p.limits.acceleration.transpose() << " j "
    << p.limits.jerk.transpose();
  return m.str();
}

}  // namespace trajan::test
