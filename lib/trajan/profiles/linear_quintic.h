#pragma once

#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Linear segments with quintic blends (5-1-5), one joint: the plan of LFPB through via points (the notes'
// (5.1.1)-(5.1.7)) with every parabolic blend replaced by the quintic from (q, v_in, 0) to (q', v_out, 0) over the same
// blend duration. The quintic covers the same displacement, (v_in + v_out) t_b / 2 (its velocity is the symmetric
// smoothstep v_in + (v_out - v_in)(3 s^2 - 2 s^3)), so the straight lines are LFPB's; but the acceleration is
// continuous, zero at both ends of every blend, with peak 1.5 |v_out - v_in| / t_b. Planning with blend
// acceleration peak / 1.5 therefore makes `peak_acceleration` the exact maximum |qdd|. Times t_0 .. t_n, n >= 1;
// starts and ends at rest; like LFPB, the blends cut the corners at the via points.
PiecewisePolynomial linear_quintic_blends(std::vector<double> times, std::vector<double> q, double peak_acceleration);
// Blends of a given duration instead: lines_and_blends_of_duration(times, q, duration, BlendShape::kQuintic).

}  // namespace trajan
