#pragma once

// The last step of path-min-time (issue 21): its stages collocate the limits at grid points, so between them the
// written trajectory can exceed a limit by what the grid misses (TOPP-RA: second order in the step; the jerk-limited
// stage: the sag of its cubics). Running the whole trajectory `factor` times slower scales velocity, acceleration
// and jerk by 1 / factor, 1 / factor^2, 1 / factor^3 exactly, so the smallest factor that makes them hold at the
// exact extrema of the written polynomials is computed once; the path speed against a speed limit (feeds) is checked
// at the exact extrema of sdot. The torque has a part (gravity, offsets) that does not scale: it is checked at the
// grid points and kTorqueChecksPerInterval points inside each interval, and the factor raised until it holds there.

#include "trajan/path/time_optimal_parameterisation.h"

namespace trajan {

inline constexpr int kTorqueChecksPerInterval = 4;

// Slows `path` (trajectory, timing, x) down by the smallest such factor (>= 1) and records it in path.time_scale.
void slow_down_to_limits(TimeOptimalPath& path, const JointLimits& limits, const ParameterisationOptions& options);

}  // namespace trajan
