#pragma once

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Minimum time from rest to rest under |qd| <= vmax and |qdd| <= amax: the trapezoidal velocity profile (LFPB with
// the blend acceleration at the limit). Cruise at vmax when |h| >= vmax^2 / amax, T = |h| / vmax + vmax / amax;
// otherwise a triangle, T = 2 sqrt(|h| / amax) (Biagiotti & Melchiorri (3.8)-(3.9)). Starts at t = 0.
double trapezoid_duration(double h, double vmax, double amax);
PiecewisePolynomial trapezoid(double q0, double q1, double vmax, double amax);

}  // namespace trajan
