#pragma once

// The linear-circular path (profiles/linear_circular.h: straight lines joined by tangent circular arcs, the path of
// Kunz & Stilman's time-optimal trajectory generation, TOTG) as a path q(s) for the parameterisations, which take
// piecewise polynomials: each line exactly, each arc by quintic Hermite pieces of at most kArcPieceAngle that meet
// the circle's point, tangent and curvature at their ends. The Hermite error on a circle of radius r and piece
// angle theta is r theta^6 / 46,080 in position (the interpolation bound, f^(6) = 1 / r^5), and, measured, about
// 3e-9 / r in q'' at pi / 64: the acceleration limits on the arcs hold to that relative accuracy. s is the arc
// length, q' and q'' step where a line meets an arc (the curvature 0 against 1 / r) and q' reverses at a via point
// that turns back (a stop).

#include <cmath>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/linear_circular.h"

namespace trajan {

inline constexpr double kArcPieceAngle = M_PI / 64.0;  // [rad]

PiecewisePolynomial polynomial_path(const LinearCircularPath& path);

// The linear-circular trajectory (its speed law along the path) in the same polynomials, for what takes piecewise
// polynomials (compare): polynomial_path timed by the speed law's s(t) (timed_path.h).
PiecewisePolynomial polynomial_trajectory(const LinearCircularTrajectory& trajectory);

}  // namespace trajan
