#pragma once

// A path q(s) followed at a timing s(t), as the trajectory q(s(t)) in exact polynomials: on each timing segment
// s(t) is a polynomial, and where it crosses a break of the path (the root of s(t) - b) the segment is split, so
// each piece composes one path polynomial with one timing polynomial (degree deg q * deg s).

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// timing: one joint, non-decreasing, within [path.start_time(), path.end_time()] (within rounding). Pieces shorter
// than 1e-12 of their timing segment (a crossing within rounding of its end) are merged into their neighbour.
PiecewisePolynomial compose_timing(const PiecewisePolynomial& path, const PiecewisePolynomial& timing);

}  // namespace trajan
