#pragma once

// The summary (core/trajectory_summary.h) of a linear-circular trajectory from exact extrema, as summarise() gives
// for polynomial trajectories. The speed law makes every axis a closed form on each of its segments: on a line with
// unit direction u, x' = w u and x'' = w' u (w linear in t, w' constant, x''' = 0); on an arc, where the path speed
// w is constant, with theta = (s - s_0) / r,
//   x' = w (d cos theta + n sin theta),  x'' = (w^2 / r) (n cos theta - d sin theta),
//   x''' = -(w^3 / r^2) (d cos theta + n sin theta)
// (d the incoming direction, n the normal towards the centre: linear_circular.h), so each peak is a sinusoid's
// maximum over an interval (its ends, or its crest where that lies inside) and each integral of a square is closed.
// The acceleration steps where a line meets an arc and at the trapezoid's corners: there the jerk is an impulse, so
// peak_jerk and jerk_integral are +infinity on every axis whose acceleration steps.

#include "trajan/core/joint_limits.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/profiles/linear_circular.h"

namespace trajan {

// Rest to rest (the trajectory starts and ends at zero acceleration).
TrajectorySummary summarise(const LinearCircularTrajectory& trajectory, const JointLimits& limits);

}  // namespace trajan
