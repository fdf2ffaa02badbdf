#pragma once

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Minimum time from rest to rest under |qdd| <= amax alone (the notes' "Minimum Time Trajectory", with erratum 5):
// qdd = s amax on [0, ts], -s amax on [ts, 2 ts], ts = sqrt(|h| / amax), s = sign(h), h = q1 - q0.
// The velocity peaks at sqrt(|h| amax); no velocity limit applies. Starts at t = 0. Throws InvalidInput for h = 0.
double bang_bang_duration(double h, double amax);
PiecewisePolynomial bang_bang(double q0, double q1, double amax);

}  // namespace trajan
