#include "trajan/profiles/trapezoid.h"

#include <cmath>

#include "trajan/core/error.h"
#include "trajan/core/joint_limits.h"
#include "trajan/core/segment_builder.h"

namespace trajan {
namespace {

struct TrapezoidTimes {
  double blend;   // [s] acceleration (and deceleration) time
  double cruise;  // [s] time at constant velocity
  double peak;    // [rad/s] cruise velocity, |.|
};

TrapezoidTimes trapezoid_times(double h, double vmax, double amax) {
  const double distance = std::abs(h);
  if (distance >= vmax * vmax / amax) return {vmax / amax, distance / vmax - vmax / amax, vmax};
  const double blend = std::sqrt(distance / amax);
  return {blend, 0.0, amax * blend};
}

}  // namespace

double trapezoid_duration(double h, double vmax, double amax) {
  const TrapezoidTimes t = trapezoid_times(h, vmax, amax);
  return 2.0 * t.blend + t.cruise;
}

PiecewisePolynomial trapezoid(double q0, double q1, double vmax, double amax) {
  if (!(vmax > 0.0)) throw InvalidInput(not_positive_message("velocity limit", 0, vmax));
  if (!(amax > 0.0)) throw InvalidInput(not_positive_message("acceleration limit", 0, amax));
  // Without an acceleration limit the velocity would step: no trapezoid (found by fuzzing: NaN from inf * 0).
  if (!std::isfinite(amax)) throw InvalidInput("a trapezoid needs a finite acceleration limit");
  const double h = q1 - q0;
  if (h == 0.0) throw InvalidInput("a trapezoid needs a nonzero displacement");
  const TrapezoidTimes t = trapezoid_times(h, vmax, amax);
  const double a = std::copysign(amax, h);
  const double v = std::copysign(t.peak, h);
  const double q_blend = q0 + a * t.blend * t.blend / 2.0;
  SegmentBuilder b(0.0);
  b.add(t.blend, {q0, 0.0, a / 2.0});
  b.add(t.cruise, {q_blend, v});
  b.add(t.blend, {q1 - a * t.blend * t.blend / 2.0, v, -a / 2.0});
  return b.build();
}

}  // namespace trajan
