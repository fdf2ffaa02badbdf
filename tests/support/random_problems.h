#pragma once

// Seeded random via-point problems shared by the optimiser tests: joints x (vias + 2) waypoints uniform in [-2, 2],
// per-joint limits V 2, A 4, J 20, each scaled by a factor in [0.7, 1.3]; the same at extreme scale with moving ends;
// and a description to print beside a failure.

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

// Jerk-dominated problems with moving ends: random_via_problem(2 + seed % 3, 1 + (seed / 3) % 4, seed) with jerk
// limits 1e-3 (even seeds) or 1e-2 (odd) of the accelerations (each times [0.7, 1.3]: ramps A/J of 77-1,430 s),
// boundary velocities within 0.8 of the limits and boundary accelerations within 0.003 (even) or 0.05 (odd) of them.
inline Problem random_moving_ends_problem(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> scale(0.7, 1.3), share(-0.8, 0.8);
  const int joints = 2 + static_cast<int>(seed % 3), vias = 1 + static_cast<int>((seed / 3) % 4);
  Problem p = random_via_problem(joints, vias, seed);
  for (int i = 0; i < joints; ++i) p.limits.jerk[i] = p.limits.acceleration[i] * 1e-3 * scale(rng) * (seed % 2 ? 10 : 1);
  Eigen::VectorXd v0(joints), v1(joints), a0(joints), a1(joints);
  const double acceleration_share = seed % 2 ? 0.05 : 0.003;
  for (int i = 0; i < joints; ++i) {
    v0[i] = share(rng) * p.limits.velocity[i];
    v1[i] = share(rng) * p.limits.velocity[i];
    a0[i] = share(rng) * p.limits.acceleration[i] * acceleration_share;
    a1[i] = share(rng) * p.limits.acceleration[i] * acceleration_share;
  }
  p.waypoints.front().qd = v0;
  p.waypoints.back().qd = v1;
  p.waypoints.front().qdd = a0;
  p.waypoints.back().qdd = a1;
  return p;
}

inline std::string describe(const Problem& p) {
  std::ostringstream m;
  m.precision(12);
  for (const Waypoint& w : p.waypoints) m << "[" << w.q.transpose() << "] ";
  m << "v " << p.limits.velocity.transpose() << " a " << p.limits.acceleration.transpose() << " j "
    << p.limits.jerk.transpose();
  if (p.waypoints.front().qd) m << " qd0 " << p.waypoints.front().qd->transpose();
  if (p.waypoints.front().qdd) m << " qdd0 " << p.waypoints.front().qdd->transpose();
  if (p.waypoints.back().qd) m << " qd1 " << p.waypoints.back().qd->transpose();
  if (p.waypoints.back().qdd) m << " qdd1 " << p.waypoints.back().qdd->transpose();
  return m.str();
}

}  // namespace trajan::test
