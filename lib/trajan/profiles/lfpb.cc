#include "trajan/profiles/lfpb.h"

#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/core/segment_builder.h"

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
  const double ab = std::copysign(blend_acceleration, h);
  const double minimum = 4.0 * std::abs(h) / (duration * duration);  // (5.1.4)
  double discriminant = ab * ab * duration * duration - 4.0 * ab * h;
  if (discriminant < 0.0) {
    // At equality in (5.1.4) rounding may leave a tiny negative discriminant: that is the triangle, t_b = td / 2.
    if (blend_acceleration >= minimum * (1.0 - 1e-12)) {
      discriminant = 0.0;
    } else {
      std::ostringstream m;
      m << "LFPB blend acceleration " << blend_acceleration << " is below 4|h|/td^2 = " << minimum
        << " (5.1.4) for displacement " << h << " over " << duration << " s: the blends cannot meet";
      throw InvalidInput(m.str());
    }
  }
  return duration / 2.0 - std::sqrt(discriminant) / (2.0 * std::abs(ab));
}

PiecewisePolynomial lfpb(double q0, double q1, double duration, double blend_acceleration) {
  const double h = q1 - q0;
  const double tb = lfpb_blend_time(h, duration, blend_acceleration);
  SegmentBuilder b(0.0);
  if (h == 0.0) {
    b.add(duration, {q0});
    return b.build();
  }
  const double ab = std::copysign(blend_acceleration, h);
  const double v = ab * tb;  // velocity match (5.1.1)
  b.add(tb, {q0, 0.0, ab / 2.0});
  b.add(duration - 2.0 * tb, {q0 + ab * tb * tb / 2.0, v});
  b.add(tb, {q1 - ab * tb * tb / 2.0, v, -ab / 2.0});
  return b.build();
}

}  // namespace trajan
