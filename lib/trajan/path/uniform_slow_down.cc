#include "trajan/path/uniform_slow_down.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "trajan/dynamics/inverse_dynamics.h"

namespace trajan {
namespace {

// The factor the kinematic limits need: |qd|, |qdd|, |qddd| at the exact extrema of the polynomials (by factor,
// factor^2, factor^3), and the path speed against options.speed_limit at the extrema of sdot (exact where the speed
// limit is constant along each grid interval, as a feed along one G-code run).
double kinematic_scale(const PiecewisePolynomial& q, const PiecewisePolynomial& timing, const JointLimits& limits,
                       const ParameterisationOptions& options) {
  double scale = 1.0;
  const std::array<const Eigen::VectorXd*, 3> bound{&limits.velocity, &limits.acceleration, &limits.jerk};
  for (int order = 1; order <= 3; ++order) {
    const Eigen::VectorXd& limit = *bound[static_cast<std::size_t>(order - 1)];
    if (!limit.array().isFinite().any()) continue;  // the exact extrema cost a root search per segment and joint
    const std::vector<PeakValue> peak = q.peak_abs(order);
    for (int i = 0; i < q.num_joints(); ++i) scale = std::max(scale, std::pow(peak[i].value / limit[i], 1.0 / order));
  }
  for (int k = 0; options.speed_limit && k < timing.num_segments(); ++k) {
    // s = c0 + c1 tau + c2 tau^2 + c3 tau^3 (c3 = 0 for TOPP-RA's quadratics)
    const std::span<const double> coefficients = timing.coefficients(k, 0);
    std::array<double, 4> c{};
    std::copy(coefficients.begin(), coefficients.end(), c.begin());
    const double length = timing.breaks()[k + 1] - timing.breaks()[k];
    std::array<double, 3> at{0.0, length, 0.0};
    const double peak = c[3] != 0.0 ? -c[2] / (3.0 * c[3]) : -1.0;  // where sddot = 2 c2 + 6 c3 tau vanishes
    const int count = peak > 0.0 && peak < length ? 3 : 2;
    at[2] = peak;
    for (int m = 0; m < count; ++m) {
      const double tau = at[m], speed = c[1] + tau * (2.0 * c[2] + 3.0 * c[3] * tau);
      const double s = c[0] + tau * (c[1] + tau * (c[2] + tau * c[3]));
      scale = std::max(scale, speed / options.speed_limit(s));
    }
  }
  return scale;
}

// max |tau| / tau_max at the grid points and kTorqueChecksPerInterval points inside each interval.
double torque_use(const PiecewisePolynomial& q, const Robot& robot) {
  const RigidBodyModel dynamics(robot);
  double use = 0.0;
  for (int k = 0; k < q.num_segments(); ++k) {
    for (int m = 0; m <= kTorqueChecksPerInterval + 1; ++m) {
      const double t = q.breaks()[k] + (q.breaks()[k + 1] - q.breaks()[k]) * m / (kTorqueChecksPerInterval + 1);
      const Eigen::VectorXd tau = inverse_dynamics(dynamics, q.derivative_on_segment(k, t, 0),
                                                   q.derivative_on_segment(k, t, 1), q.derivative_on_segment(k, t, 2));
      for (int i = 0; i < q.num_joints(); ++i) use = std::max(use, std::abs(tau[i]) / robot.links[i].torque_limit);
    }
  }
  return use;
}

}  // namespace

void slow_down_to_limits(TimeOptimalPath& path, const JointLimits& limits, const ParameterisationOptions& options) {
  double scale = kinematic_scale(path.trajectory, path.timing, limits, options);
  for (int attempt = 0; options.robot != nullptr && attempt < 50; ++attempt) {
    const double torque = torque_use(path.trajectory.time_scaled(scale), *options.robot);
    if (torque <= 1.0) break;
    scale *= 1.0 + std::max(torque - 1.0, 1e-9);
  }
  path.trajectory = path.trajectory.time_scaled(scale);
  path.timing = path.timing.time_scaled(scale);
  for (double& x : path.x) x /= scale * scale;
  path.time_scale = scale;
}

}  // namespace trajan
