#pragma once

// path-min-time on a G-code program (issue 21): the tool follows the programmed moves themselves, not a joint-space
// profile between their IK'd points. The points are split into runs the tool takes without stopping: one straight
// line (collinear moves) or one arc, so that it stops at the program's stops, at orientation changes, at corners and
// where a line meets an arc; each run is a task-space path (path/cartesian_path)
// parameterised in minimum time (path/time_optimal_parameterisation) under the joint limits, the drives' torque
// limits and each move's feed rate on the tool speed, from rest to rest; the runs are joined by the dwells.

#include <optional>
#include <ostream>
#include <string>

#include "task_space_input.h"
#include "trajan/core/piecewise_polynomial.h"
#include "trajan/path/time_optimal_parameterisation.h"
#include "trajan/profiles/problem.h"

namespace trajan::cli {

// What path-min-time produced, and how its stages ended.
struct PathMinTime {
  PiecewisePolynomial trajectory;
  int friction_passes = 0;  // of TOPP-RA's friction fixed point (the joint path; the largest over a program's runs)
  // The jerk-limited stage, where a jerk limit is finite: over a program's runs, the first run that did not converge
  // (else the last), the iterations and seconds summed, the seed durations summed.
  JerkStage jerk_stage;
  double time_scale = 1.0;  // the uniform slow-down for the limits between the grid points (the largest over runs)
};

// Reports (to `report`, when given) the runs, the events with their times, the largest distance of the tool from the
// programmed path and the largest tool speed / feed. `robot` carries the torque limits (nullptr: kinematic limits
// and feeds only).
PathMinTime follow_program(const Problem& problem, const GcodeRun& run, const Robot* robot, int intervals,
                           std::ostream* report);

// path-min-time on a problem: along the program's moves (follow_program) when there is one, else along the
// quintic joint path through the waypoints (which may give no t, qd or qdd). `robot`: the torque limits, or none.
PathMinTime path_min_time(const Problem& problem, const std::optional<GcodeRun>& run, const Robot* robot,
                          int intervals, std::ostream* report);

// A line on how the jerk-limited stage ended, e.g. "Ipopt Solve_Succeeded (success), 41 iterations, 120 ms".
std::string describe(const JerkStage& stage);

// Whether some joint of the robot has a finite torque limit.
bool has_torque_limits(const Robot& robot);

}  // namespace trajan::cli
