#include "trajan/profiles/bang_bang.h"

#include <cmath>

#include "trajan/core/error.h"
#include "trajan/core/joint_limits.h"
#include "trajan/core/segment_builder.h"

namespace trajan {

double bang_bang_duration(double h, double amax) { return 2.0 * std::sqrt(std::abs(h) / amax); }

PiecewisePolynomial bang_bang(double q0, double q1, double amax) {
  if (!(amax > 0.0)) throw InvalidInput(not_positive_message("acceleration limit", 0, amax));
  if (!std::isfinite(amax)) throw InvalidInput("bang-bang needs a finite acceleration limit");
  const double h = q1 - q0;
  if (h == 0.0) throw InvalidInput("bang-bang needs a nonzero displacement");
  const double ts = std::sqrt(std::abs(h) / amax);
  const double a = std::copysign(amax, h);
  SegmentBuilder b(0.0);
  b.add(ts, {q0, 0.0, a / 2.0});
  // Second half mirrored about the goal: q = q1 - a (2 ts - t)^2 / 2, written in local time.
  b.add(ts, {q0 + a * ts * ts / 2.0, a * ts, -a / 2.0});
  return b.build();
}

}  // namespace trajan
