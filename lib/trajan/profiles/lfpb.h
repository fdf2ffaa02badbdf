#pragma once

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// The notes' linear function with parabolic blends over a given duration td and blend acceleration |qdd_b|
// (5.1.1)-(5.1.3): t_b = td/2 - sqrt(ab^2 td^2 - 4 ab h) / (2 ab), ab = sign(h) |qdd_b|. Requires
// |qdd_b| >= 4 |h| / td^2 (5.1.4); at equality the linear part vanishes. Zero displacement gives a constant.
// Starts at t = 0.
double lfpb_blend_time(double h, double duration, double blend_acceleration);
PiecewisePolynomial lfpb(double q0, double q1, double duration, double blend_acceleration);

}  // namespace trajan
