#include "trajan/profiles/linear_quintic.h"

#include <sstream>

#include "trajan/core/error.h"
#include "trajan/core/segment_builder.h"
#include "trajan/profiles/lfpb.h"
#include "trajan/profiles/lfpb_via_points.h"
#include "trajan/profiles/quintic.h"

namespace trajan {
namespace {

// The peak of the smoothstep acceleration 6 dv / t_b (s - s^2) is 1.5 dv / t_b, against dv / t_b for a parabola.
constexpr double kPeakRatio = 1.5;

// Appends the quintic blend from (q, v_in, 0) to (q + (v_in + v_out) t_b / 2, v_out, 0).
void add_blend(SegmentBuilder& b, double duration, double q, double v_in, double v_out) {
  if (duration <= 0.0) return;
  const std::array<double, 6> c =
      quintic_coefficients<double>(q, (v_in + v_out) * duration / 2.0, v_in, v_out, 0.0, 0.0, duration);
  b.add(duration, {c[0], c[1], c[2], c[3], c[4], c[5]});
}

}  // namespace

PiecewisePolynomial linear_quintic_blends(const std::vector<double>& times, const std::vector<double>& q,
                                          double peak_acceleration) {
  const double ab = peak_acceleration / kPeakRatio;
  SegmentBuilder b(times.front());
  if (q.size() == 2) {
    const double T = times[1] - times[0], h = q[1] - q[0];
    const double tb = lfpb_blend_time(h, T, ab);
    const double v = h / (T - tb);
    add_blend(b, tb, q[0], 0.0, v);
    b.add(T - 2.0 * tb, {q[0] + v * tb / 2.0, v});
    add_blend(b, tb, q[1] - v * tb / 2.0, v, 0.0);
    return b.build();
  }
  LfpbViaPointsPlan plan;
  try {
    plan = plan_lfpb_via_points(times, q, ab);
  } catch (const InvalidInput& e) {
    std::ostringstream m;
    m << e.what() << " (the quintic blends' peak acceleration " << peak_acceleration
      << " plans like LFPB's blend acceleration " << ab << ")";
    throw InvalidInput(m.str());
  }
  const std::size_t n = q.size() - 1;
  // As lfpb_via_points: line k passes through (t_{k+1}, q_{k+1}), the last through (t_{n-1}, q_{n-1}).
  const auto line = [&](std::size_t k, double t) {
    const std::size_t anchor = (k + 1 < n) ? k + 1 : n - 1;
    return q[anchor] + plan.linear_velocity[k] * (t - times[anchor]);
  };
  add_blend(b, plan.blend_duration[0], q[0], 0.0, plan.linear_velocity[0]);
  for (std::size_t k = 0; k < n; ++k) {
    const double v = plan.linear_velocity[k];
    b.add(plan.linear_duration[k], {line(k, b.end_time()), v});
    const bool last = (k + 1 == n);
    const double blend = last ? plan.blend_duration[n] : plan.blend_duration[k + 1];
    const double blend_start = last ? times[n] - blend : times[k + 1] - blend / 2.0;
    add_blend(b, blend, line(k, blend_start), v, last ? 0.0 : plan.linear_velocity[k + 1]);
  }
  return b.build();
}

}  // namespace trajan
