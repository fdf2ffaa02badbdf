#pragma once

// path-min-time on a joint-space problem (issue 21): the problem's path, the lines and arcs of profile linear-circular
// with its blend (linear_circular_path: TOTG's path) or else the quintic joint path through its waypoints (joint_path),
// parameterised by TOPP-RA (time_optimal_parameterisation) under its velocity and acceleration limits and, with a
// robot, the robot's torque limits, then under its jerk limits where it has any (jerk_limited_parameterisation);
// from rest to rest, the timing chosen by the parameterisation.

#include "trajan/path/time_optimal_parameterisation.h"
#include "trajan/profiles/problem.h"

namespace trajan {

// Throws InvalidInput naming a waypoint that gives a time, velocity or acceleration (the path is followed from rest
// to rest and timed by the parameterisation), and for what time_optimal_parameterisation refuses.
TimeOptimalPath path_min_time(const Problem& problem, const Robot* robot, int grid_intervals = 1000);

}  // namespace trajan
