#include "trajan/profiles/lfpb.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {

double lfpb_blend_time(double h, double duration, double blend_acceleration) {
  if (!(duration > 0.0)) {
    std::ostringstream m;
    m << "LFPB duration " << duration << " s must be positive";
    throw InvalidInput(m.str());
  }
  if (!(blend_acceleration > 0.0)) {
    std::ostringstream m;
    m << "LFPB blend acceleration " << blend_acceleration << " must be positive";
    throw InvalidInput(m.str());
  }
  if (h == 0.0) return 0.0;
  const double minimum = 4.0 * std::abs(h) / (duration * duration);  // (5.1.4)
  // (5.1.3): t_b = td / 2 - sqrt(td^2 / 4 - |h| / |qdd_b|).
  const double half = duration / 2.0, x = std::abs(h) / blend_acceleration;
  if (x > half * half) {
    // At equality in (5.1.4) rounding may leave x slightly above (td / 2)^2: that is the triangle, t_b = td / 2.
    if (blend_acceleration >= minimum * (1.0 - 1e-12)) return half;
    std::ostringstream m;
    m << "LFPB blend acceleration " << blend_acceleration << " is below 4|h|/td^2 = " << minimum
      << " (5.1.4) for displacement " << h << " over " << duration << " s: the blends cannot meet";
    throw InvalidInput(m.str());
  }
  return blend_before_line(half, x);
}

double blend_before_line(double d, double x) { return x / (d + std::sqrt(d * d - x)); }

PiecewisePolynomial lfpb(double q0, double q1, double duration, double blend_acceleration, double start_time) {
  const double h = q1 - q0;
  const double tb = lfpb_blend_time(h, duration, blend_acceleration);
  SegmentBuilder b(start_time);
  if (h == 0.0) {
    b.add(duration, {q0});
    return b.build();
  }
  const double ab = std::copysign(blend_acceleration, h);
  const double v = ab * tb;  // velocity match (5.1.1)
  require_resolved_blend(b, tb, v, std::abs(v));
  b.add(tb, {q0, 0.0, ab / 2.0});
  b.add(duration - 2.0 * tb, {q0 + ab * tb * tb / 2.0, v});
  require_resolved_blend(b, tb, -v, std::abs(v));
  b.add(tb, {q1 - ab * tb * tb / 2.0, v, -ab / 2.0});
  return b.build();
}

void require_resolved_blend(const SegmentBuilder& b, double duration, double velocity_change, double velocity_scale) {
  // On the time axis a segment's local time is off by up to an ulp of t, so the velocity at the blend's end is off by
  // |change| ulp / t_b; a blend the builder drops leaves the whole change as a jump. Allowed: the boundary checks'
  // rounding (profile_registry.cc), 1e-9 (1 + the velocity scale).
  const double time_rounding = std::numeric_limits<double>::epsilon() * std::abs(b.end_time() + duration);
  const double velocity_error = std::abs(velocity_change) * (b.keeps(duration) ? time_rounding / duration : 1.0);
  if (velocity_error <= 1e-9 * (1.0 + velocity_scale)) return;
  std::ostringstream m;
  m << "the blend at t = " << b.end_time() << " s lasts " << duration
    << " s, too short for the time axis there: its velocity change " << velocity_change << " would be off by "
    << velocity_error << "; lengthen the blend (a lower blend acceleration or a longer blend duration)";
  throw InvalidInput(m.str());
}

}  // namespace trajan
