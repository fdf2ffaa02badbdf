#include "trajan/profiles/double_s_via_points.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "trajan/core/constant_jerk.h"
#include "trajan/core/error.h"
#include "trajan/core/segment_builder.h"
#include "trajan/profiles/double_s.h"

namespace trajan {
namespace {

// A lengthened line is made this much longer than the blends need, so that the re-planning ends after finitely many
// rounds instead of creeping up on the fixed point.
constexpr double kLengthMargin = 1e-9;
constexpr int kMaxRounds = 10000;

void check_inputs(const Eigen::MatrixXd& q, const JointLimits& limits, const Eigen::VectorXd& vs,
                  const Eigen::VectorXd& vg) {
  if (q.rows() < 2) throw InvalidInput("double-s through via points needs at least two waypoints");
  for (int i = 0; i < q.cols(); ++i) {
    for (const auto& [name, value] : {std::pair{"velocity limit", limits.velocity[i]},
                                      std::pair{"acceleration limit", limits.acceleration[i]},
                                      std::pair{"jerk limit", limits.jerk[i]}}) {
      if (!(value > 0.0)) throw InvalidInput(not_positive_message(name, i, value));
      if (!std::isfinite(value)) {
        std::ostringstream m;
        m << "double-s needs a finite " << name << " for joint " << i + 1;
        throw InvalidInput(m.str());
      }
    }
    for (const auto& [name, v] : {std::pair{"start", vs[i]}, std::pair{"goal", vg[i]}}) {
      if (std::abs(v) > limits.velocity[i]) {
        std::ostringstream m;
        m << "double-s " << name << " velocity " << v << " of joint " << i + 1 << " exceeds its velocity limit "
          << limits.velocity[i];
        throw InvalidInput(m.str());
      }
    }
  }
}

// The velocity before corner k (k = 0: the start's) and after it (k = n: the goal's).
Eigen::VectorXd velocity_into(const DoubleSViaPointPlan& p, int k) {
  return k == 0 ? p.start_velocity : Eigen::VectorXd(p.line_velocities.row(k - 1).transpose());
}
Eigen::VectorXd velocity_out_of(const DoubleSViaPointPlan& p, int k) {
  return k == p.line_velocities.rows() ? p.goal_velocity : Eigen::VectorXd(p.line_velocities.row(k).transpose());
}

// The slowest joint's fastest velocity change at corner k.
double blend_needed(const DoubleSViaPointPlan& p, int k, const JointLimits& limits) {
  const Eigen::VectorXd dv = (velocity_out_of(p, k) - velocity_into(p, k)).cwiseAbs();
  double d = 0.0;
  for (int i = 0; i < dv.size(); ++i) {
    d = std::max(d, fastest_velocity_change(dv[i], limits.acceleration[i], limits.jerk[i]).second);
  }
  return d;
}

// One joint's velocity change by dv in exactly `duration` (>= its fastest): a triangle of acceleration when its peak
// 2 dv / D stays within amax (jerk 4 dv / D^2 <= jmax then), else a trapezoid at amax whose ramps take
// D - dv / amax >= amax / jmax. Three constant-jerk phases; a zero change is one phase at zero jerk.
std::array<ConstantJerkPhase<double>, 3> blend_phases(double dv, double duration, double amax) {
  if (dv == 0.0 || duration == 0.0) return {{{duration, 0.0}, {0.0, 0.0}, {0.0, 0.0}}};
  const double s = dv > 0.0 ? 1.0 : -1.0;
  const double magnitude = std::abs(dv);
  const double ramp = 2.0 * magnitude / duration <= amax ? duration / 2.0 : duration - magnitude / amax;
  const double peak = magnitude / (duration - ramp);
  return {{{ramp, s * peak / ramp}, {duration - 2.0 * ramp, 0.0}, {ramp, -s * peak / ramp}}};
}

}  // namespace

DoubleSViaPointPlan plan_double_s_via_points(const Eigen::MatrixXd& q, const JointLimits& limits,
                                             const Eigen::VectorXd& start_velocity,
                                             const Eigen::VectorXd& goal_velocity) {
  check_inputs(q, limits, start_velocity, goal_velocity);
  const int segments = static_cast<int>(q.rows()) - 1;
  const int joints = static_cast<int>(q.cols());
  DoubleSViaPointPlan p;
  p.start_velocity = start_velocity;
  p.goal_velocity = goal_velocity;
  p.blend_durations.assign(static_cast<std::size_t>(segments) + 1, 0.0);
  p.corners = q;
  p.line_velocities = Eigen::MatrixXd::Zero(segments, joints);
  std::vector<double> h(static_cast<std::size_t>(segments), 0.0);
  std::vector<double>& D = p.blend_durations;

  // The corners at the ends and the line velocities for the current h and D.
  const auto place_lines = [&] {
    p.corners.row(0) = q.row(0) + start_velocity.transpose() * D.front() / 2.0;
    p.corners.row(segments) = q.row(segments) - goal_velocity.transpose() * D.back() / 2.0;
    for (int k = 0; k < segments; ++k) {
      const Eigen::RowVectorXd dq = p.corners.row(k + 1) - p.corners.row(k);
      h[k] = std::max(h[k], (dq.cwiseAbs().array() / limits.velocity.transpose().array()).maxCoeff());
      p.line_velocities.row(k) = h[k] > 0.0 ? Eigen::RowVectorXd(dq / h[k]) : Eigen::RowVectorXd::Zero(joints);
    }
  };

  // First the tight timing, h_k = max(velocity minimum, (D_k + D_{k+1}) / 2) with D_k the fastest blends for the
  // velocities h gives, found by damped fixed-point rounds (the undamped map oscillates: a longer line needs
  // shorter blends), starting from the velocity limit's line durations.
  place_lines();
  for (int round = 0; round < 200; ++round) {
    for (int k = 0; k <= segments; ++k) D[k] = blend_needed(p, k, limits);
    const std::vector<double> before = h;
    for (int k = 0; k < segments; ++k) h[k] = (h[k] + (D[k] + D[k + 1]) / 2.0) / 2.0;
    place_lines();  // lines the velocity limit holds longer stay so
    double change = 0.0;
    for (int k = 0; k < segments; ++k) change = std::max(change, std::abs(h[k] - before[k]) / std::max(h[k], 1e-300));
    if (change < 1e-12) break;
  }
  // Then make it feasible exactly: line and blend durations only grow from here, so the rounds end (both are bounded:
  // no velocity change exceeds 2 vmax); a round that changes nothing leaves a plan whose blends fit.
  for (int round = 0;; ++round) {
    if (round == kMaxRounds) {
      throw std::runtime_error("double-s through via points: the blend timing did not settle after " +
                               std::to_string(kMaxRounds) + " rounds (please report the problem)");
    }
    place_lines();
    bool changed = false;
    for (int k = 0; k <= segments; ++k) {
      const double needed = blend_needed(p, k, limits);
      if (needed > D[k]) {
        D[k] = needed;
        changed = true;
      }
    }
    for (int k = 0; k < segments; ++k) {
      const double needed = (D[k] + D[k + 1]) / 2.0;
      if (h[k] < needed) {
        h[k] = needed * (1.0 + kLengthMargin);
        changed = true;
      }
    }
    if (!changed) break;
  }
  p.corner_times.assign(1, D.front() / 2.0);
  for (int k = 0; k < segments; ++k) p.corner_times.push_back(p.corner_times.back() + h[k]);
  if (!(p.duration() > 0.0)) throw InvalidInput("double-s through via points: no joint moves");
  return p;
}

PiecewisePolynomial double_s_via_points(const DoubleSViaPointPlan& p, const JointLimits& limits) {
  const int segments = static_cast<int>(p.corner_times.size()) - 1;
  std::vector<PiecewisePolynomial> joints;
  for (int i = 0; i < p.corners.cols(); ++i) {
    SegmentBuilder joint(0.0);
    for (int k = 0; k <= segments; ++k) {
      const double v_in = velocity_into(p, k)[i];
      const double D = p.blend_durations[k];
      // The blend starts on the incoming line, D / 2 before the corner.
      double position = p.corners(k, i) - v_in * D / 2.0, velocity = v_in, acceleration = 0.0;
      for (const ConstantJerkPhase<double>& phase :
           blend_phases(velocity_out_of(p, k)[i] - v_in, D, limits.acceleration[i])) {
        joint.add_constant_jerk(phase.duration, position, velocity, acceleration, phase.jerk);
        advance(position, velocity, acceleration, phase.duration, phase.jerk);
      }
      if (k == segments) break;
      // The line from the end of this blend to the start of the next.
      const double v = p.line_velocities(k, i);
      const double line = p.corner_times[k + 1] - p.corner_times[k] - (D + p.blend_durations[k + 1]) / 2.0;
      joint.add(std::max(line, 0.0), {p.corners(k, i) + v * D / 2.0, v});
    }
    joints.push_back(joint.build());
  }
  return PiecewisePolynomial::stack(joints);
}

}  // namespace trajan
