#pragma once

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/core/segment_builder.h"

namespace trajan {

// The notes' linear function with parabolic blends over a given duration td and blend acceleration |qdd_b|
// (5.1.1)-(5.1.3): t_b = td/2 - sqrt(ab^2 td^2 - 4 ab h) / (2 ab), ab = sign(h) |qdd_b|. Requires
// |qdd_b| >= 4 |h| / td^2 (5.1.4); at equality the linear part vanishes. Zero displacement gives a constant.
// Starts at `start_time` (built there rather than shifted, so that require_resolved_blend judges the blends on the
// time axis they end up on).
double lfpb_blend_time(double h, double duration, double blend_acceleration);
// d - sqrt(d^2 - x) for 0 <= x <= d^2, the form of the blend durations (5.1.3), (5.1.6), (5.1.7), written
// x / (d + sqrt(d^2 - x)): the difference cancels to 0 where x << d^2 (a high blend acceleration).
double blend_before_line(double d, double x);
PiecewisePolynomial lfpb(double q0, double q1, double duration, double blend_acceleration, double start_time = 0.0);

// Throws InvalidInput where the blend appended next to `b` is too short for the time axis to resolve its velocity
// change beyond rounding at the lines' `velocity_scale` (a blend acceleration of 1e13 at t = 4 s, or 1e49 whose
// blend the builder drops: the velocity would jump). A negligible change in a short blend is harmless.
void require_resolved_blend(const SegmentBuilder& b, double duration, double velocity_change, double velocity_scale);

}  // namespace trajan
