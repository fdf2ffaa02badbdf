#include "trajan/profiles/linear_circular_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace trajan {
namespace {

// max |alpha cos(theta) + beta sin(theta)| over [theta0, theta1]: at an end, or at a crest theta* = atan2(beta,
// alpha) + m pi inside.
double sinusoid_peak(double alpha, double beta, double theta0, double theta1) {
  const auto value = [&](double theta) { return std::abs(alpha * std::cos(theta) + beta * std::sin(theta)); };
  double peak = std::max(value(theta0), value(theta1));
  const double crest = std::atan2(beta, alpha);
  for (double theta = crest + std::ceil((theta0 - crest) / std::numbers::pi) * std::numbers::pi; theta < theta1;
       theta += std::numbers::pi) {
    peak = std::max(peak, std::hypot(alpha, beta));
  }
  return peak;
}

// integral over [theta0, theta1] of (alpha cos(theta) + beta sin(theta))^2 dtheta.
double sinusoid_squared_integral(double alpha, double beta, double theta0, double theta1) {
  const double half = (theta1 - theta0) / 2.0, sin2 = (std::sin(2.0 * theta1) - std::sin(2.0 * theta0)) / 4.0;
  const double sin_squared = std::pow(std::sin(theta1), 2) - std::pow(std::sin(theta0), 2);
  return alpha * alpha * (half + sin2) + beta * beta * (half - sin2) + alpha * beta * sin_squared;
}

}  // namespace

TrajectorySummary summarise(const LinearCircularTrajectory& trajectory, const JointLimits& limits) {
  const PiecewisePolynomial& law = trajectory.arc_length();
  const std::vector<PathPiece>& pieces = trajectory.path().pieces();
  const int axes = static_cast<int>(pieces.front().start.size());
  TrajectorySummary s;
  s.duration = trajectory.duration();
  s.peak_velocity = s.peak_acceleration = s.peak_jerk = Eigen::VectorXd::Zero(axes);
  Eigen::VectorXd squared_acceleration = Eigen::VectorXd::Zero(axes), squared_jerk = Eigen::VectorXd::Zero(axes);
  Eigen::VectorXd step = Eigen::VectorXd::Zero(axes);     // the largest acceleration step per axis
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(axes);  // the acceleration where the last segment ended (rest)
  for (int k = 0; k < law.num_segments(); ++k) {
    const auto u = static_cast<std::size_t>(k);
    const PathPiece& p = pieces[static_cast<std::size_t>(trajectory.speed_law().piece_of_segment[u])];
    const double t0 = law.breaks()[u], t1 = law.breaks()[u + 1];
    const double s0 = law.derivative_on_segment(k, t0, 0)[0], s1 = law.derivative_on_segment(k, t1, 0)[0];
    const double w0 = law.derivative_on_segment(k, t0, 1)[0], w1 = law.derivative_on_segment(k, t1, 1)[0];
    const double dw = law.derivative_on_segment(k, t0, 2)[0];
    Eigen::VectorXd first(axes), last(axes);  // the acceleration at the segment's ends
    if (!p.is_arc) {
      for (int i = 0; i < axes; ++i) {
        const double along = std::abs(p.direction[i]);
        s.peak_velocity[i] = std::max(s.peak_velocity[i], std::max(std::abs(w0), std::abs(w1)) * along);
        s.peak_acceleration[i] = std::max(s.peak_acceleration[i], std::abs(dw) * along);
        squared_acceleration[i] += dw * dw * along * along * (t1 - t0);
      }
      first = last = dw * p.direction;
    } else {
      if (std::abs(dw) > 1e-9 * std::max(1.0, std::abs(w0)) / std::max(t1 - t0, 1e-300)) {
        throw std::logic_error("the linear-circular speed law changes the path speed on an arc");
      }
      const double w = w0, r = p.radius;
      const double theta0 = (s0 - p.start_s) / r, theta1 = (s1 - p.start_s) / r;
      const double dt_dtheta = r / w;  // theta advances at w / r
      for (int i = 0; i < axes; ++i) {
        const double d = p.direction[i], n = p.normal[i];
        s.peak_velocity[i] = std::max(s.peak_velocity[i], w * sinusoid_peak(d, n, theta0, theta1));
        s.peak_acceleration[i] = std::max(s.peak_acceleration[i], w * w / r * sinusoid_peak(n, -d, theta0, theta1));
        s.peak_jerk[i] = std::max(s.peak_jerk[i], w * w * w / (r * r) * sinusoid_peak(d, n, theta0, theta1));
        squared_acceleration[i] +=
            std::pow(w * w / r, 2) * dt_dtheta * sinusoid_squared_integral(n, -d, theta0, theta1);
        squared_jerk[i] +=
            std::pow(w * w * w / (r * r), 2) * dt_dtheta * sinusoid_squared_integral(d, n, theta0, theta1);
        first[i] = w * w / r * (n * std::cos(theta0) - d * std::sin(theta0));
        last[i] = w * w / r * (n * std::cos(theta1) - d * std::sin(theta1));
      }
    }
    step = step.cwiseMax((first - previous).cwiseAbs());
    previous = last;
  }
  step = step.cwiseMax(previous.cwiseAbs());  // into rest at the end
  s.rms_acceleration = (squared_acceleration / s.duration).cwiseSqrt();
  s.jerk_integral = squared_jerk;
  for (int i = 0; i < axes; ++i) {
    if (step[i] > kContinuityTolerance * std::max(1.0, s.peak_acceleration[i])) {
      s.peak_jerk[i] = s.jerk_integral[i] = std::numeric_limits<double>::infinity();
    }
  }
  set_limit_ratios(s, limits);
  return s;
}

}  // namespace trajan
