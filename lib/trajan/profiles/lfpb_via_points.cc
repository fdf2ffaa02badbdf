#include "trajan/profiles/lfpb_via_points.h"

#include "trajan/profiles/lfpb.h"
#include "trajan/profiles/quintic.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {
namespace {

double sign(double x) { return (x > 0.0) - (x < 0.0); }

[[noreturn]] void throw_too_low(const char* where, double blend_acceleration, double needed) {
  std::ostringstream m;
  m << "LFPB blend acceleration " << blend_acceleration << " is too low for the " << where << ": it needs at least "
    << needed;
  throw InvalidInput(m.str());
}

// (5.1.6) / (5.1.7): t_b = d - sqrt(d^2 - x), x = 2|h| / |qdd_b|. Throws where x > d^2 (the blend cannot reach its
// line).
double end_blend_duration(double d, double h, double blend_acceleration, const char* where) {
  const double x = 2.0 * std::abs(h) / blend_acceleration;
  if (x > d * d) throw_too_low(where, blend_acceleration, 2.0 * std::abs(h) / (d * d));
  return blend_before_line(d, x);
}

// The lines' durations between the blends; a negative one means neighbouring blends overlap.
void set_linear_durations(LfpbViaPointsPlan& plan, const std::vector<double>& d, const char* remedy) {
  const std::size_t n = d.size();
  for (std::size_t k = 0; k < n; ++k) {
    const double before = (k == 0) ? plan.blend_duration[0] : plan.blend_duration[k] / 2.0;
    const double after = (k + 1 == n) ? plan.blend_duration[n] : plan.blend_duration[k + 1] / 2.0;
    plan.linear_duration[k] = d[k] - before - after;
    if (plan.linear_duration[k] < -1e-12 * d[k]) {
      std::ostringstream m;
      m << "LFPB blends overlap on segment " << k << " (waypoints " << k << " to " << k + 1
        << "): linear duration " << plan.linear_duration[k] << " s; " << remedy << " or lengthen the segment";
      throw InvalidInput(m.str());
    }
    plan.linear_duration[k] = std::max(0.0, plan.linear_duration[k]);
  }
}

}  // namespace

LfpbViaPointsPlan plan_lfpb_via_points(const std::vector<double>& times, const std::vector<double>& q,
                                       double blend_acceleration) {
  const std::size_t n = q.size() - 1;
  if (q.size() < 3 || times.size() != q.size()) {
    throw InvalidInput("LFPB through via points needs at least one via point and one time per waypoint");
  }
  if (!(blend_acceleration > 0.0)) {
    std::ostringstream m;
    m << "LFPB blend acceleration " << blend_acceleration << " must be positive";
    throw InvalidInput(m.str());
  }
  const double ab = blend_acceleration;
  LfpbViaPointsPlan plan;
  plan.blend_acceleration.assign(n + 1, 0.0);
  plan.blend_duration.assign(n + 1, 0.0);
  plan.linear_velocity.assign(n, 0.0);
  plan.linear_duration.assign(n, 0.0);
  std::vector<double> d(n);  // t_d of each segment
  for (std::size_t k = 0; k < n; ++k) d[k] = times[k + 1] - times[k];

  // First segment (5.1.6).
  {
    const double h = q[1] - q[0];
    const double a = sign(h) * ab;
    plan.blend_acceleration[0] = a;
    if (h != 0.0) {
      plan.blend_duration[0] = end_blend_duration(d[0], h, ab, "first segment (5.1.6)");
      plan.linear_velocity[0] = h / (d[0] - plan.blend_duration[0] / 2.0);
    }
  }
  // Last segment (5.1.7).
  {
    const double h = q[n] - q[n - 1];
    const double a = sign(-h) * ab;
    plan.blend_acceleration[n] = a;
    if (h != 0.0) {
      plan.blend_duration[n] = end_blend_duration(d[n - 1], h, ab, "last segment (5.1.7)");
      plan.linear_velocity[n - 1] = h / (d[n - 1] - plan.blend_duration[n] / 2.0);
    }
  }
  // Interior segments and the blends at the via points (5.1.5).
  for (std::size_t k = 1; k + 1 < n; ++k) plan.linear_velocity[k] = (q[k + 1] - q[k]) / d[k];
  for (std::size_t k = 1; k < n; ++k) {
    const double change = plan.linear_velocity[k] - plan.linear_velocity[k - 1];
    plan.blend_acceleration[k] = sign(change) * ab;
    plan.blend_duration[k] = std::abs(change) / ab;
  }
  set_linear_durations(plan, d, "raise the blend acceleration");
  return plan;
}

LfpbViaPointsPlan plan_lfpb_via_points_with_blend_durations(const std::vector<double>& times,
                                                            const std::vector<double>& q,
                                                            const std::vector<double>& blend_durations) {
  const std::size_t n = q.size() - 1;
  if (q.size() < 3 || times.size() != q.size() || blend_durations.size() != q.size()) {
    throw InvalidInput("LFPB through via points needs at least one via point, a time and a blend per waypoint");
  }
  std::vector<double> d(n);
  for (std::size_t k = 0; k < n; ++k) d[k] = times[k + 1] - times[k];
  const std::vector<double>& tb = blend_durations;
  for (std::size_t k : {std::size_t{0}, n}) {
    if (!(tb[k] > 0.0) || !(tb[k] < 2.0 * d[k == 0 ? 0 : n - 1])) {
      std::ostringstream m;
      m << "blend duration " << tb[k] << " s must be positive and shorter than twice the "
        << (k == 0 ? "first" : "last") << " segment (" << d[k == 0 ? 0 : n - 1] << " s)";
      throw InvalidInput(m.str());
    }
  }
  LfpbViaPointsPlan plan;
  plan.blend_duration = tb;
  plan.linear_velocity.assign(n, 0.0);
  plan.linear_duration.assign(n, 0.0);
  // (5.1.6) and (5.1.7) solved for the line velocity with t_b given; (5.1.5) for the interior lines.
  plan.linear_velocity[0] = (q[1] - q[0]) / (d[0] - tb[0] / 2.0);
  plan.linear_velocity[n - 1] = (q[n] - q[n - 1]) / (d[n - 1] - tb[n] / 2.0);
  for (std::size_t k = 1; k + 1 < n; ++k) plan.linear_velocity[k] = (q[k + 1] - q[k]) / d[k];
  plan.blend_acceleration.assign(n + 1, 0.0);
  plan.blend_acceleration[0] = plan.linear_velocity[0] / tb[0];
  plan.blend_acceleration[n] = -plan.linear_velocity[n - 1] / tb[n];
  for (std::size_t k = 1; k < n; ++k) {
    const double change = plan.linear_velocity[k] - plan.linear_velocity[k - 1];
    plan.blend_acceleration[k] = tb[k] > 0.0 ? change / tb[k] : 0.0;
  }
  set_linear_durations(plan, d, "shorten the blend duration");
  return plan;
}

PiecewisePolynomial lfpb_via_points(const std::vector<double>& times, const std::vector<double>& q,
                                    double blend_acceleration) {
  return lines_and_blends(times, q, plan_lfpb_via_points(times, q, blend_acceleration), BlendShape::kParabolic);
}

void through_midpoint(std::vector<double>& times, std::vector<double>& q) {
  if (q.size() != 2) return;
  times.insert(times.begin() + 1, (times[0] + times[1]) / 2.0);
  q.insert(q.begin() + 1, (q[0] + q[1]) / 2.0);
}

PiecewisePolynomial lines_and_blends_of_duration(std::vector<double> times, std::vector<double> q,
                                                 double blend_duration, BlendShape shape) {
  std::vector<double> durations(q.size(), blend_duration);
  if (q.size() == 2) {
    // One move: LFPB's t_b <= T / 2; the midpoint has no velocity change and so no blend.
    if (!(blend_duration <= (times[1] - times[0]) / 2.0)) {
      std::ostringstream m;
      m << "blend duration " << blend_duration << " s exceeds half the move's duration, " << (times[1] - times[0]) / 2
        << " s";
      throw InvalidInput(m.str());
    }
    through_midpoint(times, q);
    durations = {blend_duration, 0.0, blend_duration};
  }
  return lines_and_blends(times, q, plan_lfpb_via_points_with_blend_durations(times, q, durations), shape);
}

PiecewisePolynomial lines_and_blends(const std::vector<double>& times, const std::vector<double>& q,
                                     const LfpbViaPointsPlan& plan, BlendShape shape) {
  const std::size_t n = q.size() - 1;
  // Line k passes through (t_{k+1}, q_{k+1}), except the last, which passes through (t_{n-1}, q_{n-1}).
  auto line = [&](std::size_t k, double t) {
    const std::size_t anchor = (k + 1 < n) ? k + 1 : n - 1;
    return q[anchor] + plan.linear_velocity[k] * (t - times[anchor]);
  };
  SegmentBuilder b(times[0]);
  double velocity_scale = 0.0;
  for (double v : plan.linear_velocity) velocity_scale = std::max(velocity_scale, std::abs(v));
  const auto blend = [&](double duration, double q0, double v_in, double v_out, double acceleration) {
    require_resolved_blend(b, duration, v_out - v_in, velocity_scale);
    if (shape == BlendShape::kParabolic) {
      b.add(duration, {q0, v_in, acceleration / 2.0});
    } else if (duration > 0.0) {
      const std::array<double, 6> c =
          quintic_coefficients<double>(q0, (v_in + v_out) * duration / 2.0, v_in, v_out, 0.0, 0.0, duration);
      b.add(duration, {c[0], c[1], c[2], c[3], c[4], c[5]});
    }
  };
  blend(plan.blend_duration[0], q[0], 0.0, plan.linear_velocity[0], plan.blend_acceleration[0]);
  for (std::size_t k = 0; k < n; ++k) {
    const double v = plan.linear_velocity[k];
    b.add(plan.linear_duration[k], {line(k, b.end_time()), v});
    const bool last = (k + 1 == n);
    const double duration = last ? plan.blend_duration[n] : plan.blend_duration[k + 1];
    // Start the blend where the line ends: at t_{k+1} - t_b/2 (or t_n - t_bn), whatever rounding left of it.
    const double blend_start = last ? times[n] - duration : times[k + 1] - duration / 2.0;
    blend(duration, line(k, blend_start), v, last ? 0.0 : plan.linear_velocity[k + 1],
          plan.blend_acceleration[last ? n : k + 1]);
  }
  return b.build();
}

}  // namespace trajan
