#include "trajan/path/path_grid.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "trajan/dynamics/inverse_dynamics.h"

namespace trajan {
namespace {

constexpr double kStepTolerance = 1e-9;  // relative: a step in q' or q'' beyond rounding

bool tangent_steps(const Eigen::VectorXd& dq, const Eigen::VectorXd& dq_before) {
  return (dq - dq_before).norm() > kStepTolerance * std::max(dq.norm(), dq_before.norm());
}

// The step test of path_steps_at on both sides' derivatives at break k.
bool steps(const PiecewisePolynomial& path, int k, const Eigen::VectorXd& dq, const Eigen::VectorXd& dq_before,
           const Eigen::VectorXd& ddq, const Eigen::VectorXd& ddq_before) {
  const double at = path.breaks()[k];
  const double shorter = std::min(path.breaks()[k + 1] - at, at - path.breaks()[k - 1]);
  const double speed = std::max(dq.norm(), dq_before.norm());
  return tangent_steps(dq, dq_before) ||
         (ddq - ddq_before).norm() > kStepTolerance * std::max({ddq.norm(), ddq_before.norm(), speed / shorter});
}

}  // namespace

bool path_steps_at(const PiecewisePolynomial& path, int k) {
  const double at = path.breaks()[k];
  return steps(path, k, path.derivative_on_segment(k, at, 1), path.derivative_on_segment(k - 1, at, 1),
               path.derivative_on_segment(k, at, 2), path.derivative_on_segment(k - 1, at, 2));
}

std::vector<GridPoint> path_grid(const PiecewisePolynomial& path, const JointLimits& limits,
                                 const ParameterisationOptions& options) {
  const double length = path.duration();
  std::vector<double> s;
  for (int k = 0; k < path.num_segments(); ++k) {
    const double from = path.breaks()[k], to = path.breaks()[k + 1];
    const int intervals = std::max(1, static_cast<int>(std::lround(options.grid_intervals * (to - from) / length)));
    for (int j = 0; j < intervals; ++j) s.push_back(from + (to - from) * j / intervals);
  }
  s.push_back(path.end_time());
  return path_grid_at(path, limits, options, s);
}

std::vector<GridPoint> path_grid_at(const PiecewisePolynomial& path, const JointLimits& limits,
                                    const ParameterisationOptions& options, const std::vector<double>& s) {
  const int n = path.num_joints();
  // The robot without gravity, friction and offsets: a = M q', b = M q'' + C q'; and with them for c.
  std::optional<RigidBodyModel> rigid, full;
  if (options.robot != nullptr) {
    full.emplace(*options.robot);
    rigid = full;
    rigid->gravity.setZero();
    for (RigidBody& b : rigid->bodies) b.viscous = b.coulomb = b.torque_offset = 0.0;
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  std::vector<GridPoint> grid;
  for (const double at : s) {
    GridPoint g;
    g.s = at;
    g.segment = path.segment_index(at);
    g.q = path.derivative_on_segment(g.segment, at, 0);
    g.dq = path.derivative_on_segment(g.segment, at, 1);
    g.ddq = path.derivative_on_segment(g.segment, at, 2);
    g.dddq = path.derivative_on_segment(g.segment, at, 3);
    if (g.segment > 0 && at == path.breaks()[g.segment]) {  // on a break: the ending segment's side too
      const Eigen::VectorXd dq = path.derivative_on_segment(g.segment - 1, at, 1);
      const Eigen::VectorXd ddq = path.derivative_on_segment(g.segment - 1, at, 2);
      if (steps(path, g.segment, g.dq, dq, g.ddq, ddq)) {
        g.dq_before = dq;
        g.ddq_before = ddq;
        if (tangent_steps(g.dq, g.dq_before)) g.x_velocity = 0.0;  // a corner: passed at rest
      }
    }
    for (int i = 0; i < n; ++i) {
      if (g.dq[i] != 0.0) g.x_velocity = std::min(g.x_velocity, std::pow(limits.velocity[i] / g.dq[i], 2));
    }
    if (options.speed_limit) g.x_velocity = std::min(g.x_velocity, std::pow(options.speed_limit(at), 2));
    if (rigid) {
      g.a = inverse_dynamics(*rigid, g.q, zero, g.dq);
      g.b = inverse_dynamics(*rigid, g.q, g.dq, g.ddq);
      if (g.dq_before.size() > 0) {
        g.a_before = inverse_dynamics(*rigid, g.q, zero, g.dq_before);
        g.b_before = inverse_dynamics(*rigid, g.q, g.dq_before, g.ddq_before);
      }
      g.c = gravity_torques(*full, g.q);
      for (int i = 0; i < n; ++i) g.c[i] += full->bodies[static_cast<std::size_t>(i)].torque_offset;
    }
    grid.push_back(std::move(g));
  }
  return grid;
}

}  // namespace trajan
