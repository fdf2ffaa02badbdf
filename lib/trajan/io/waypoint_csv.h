#pragma once

// Waypoints from a teach-pendant recording (issue 7): a CSV of joint angles q1..qn, one row per recorded pose, with
// an optional time column t (absolute [s]); joints in the problem's units (rad, or deg when the problem says so).

#include <string>
#include <vector>

#include "trajan/io/trajectory_csv.h"
#include "trajan/profiles/problem.h"

namespace trajan::io {

// Throws InvalidInput naming the source and column when there is no q1, fewer than two rows, or times that do not
// increase. `scale` converts the file's units to SI (pi / 180 for degrees).
std::vector<Waypoint> waypoints_from_csv(const CsvTable& table, double scale);

}  // namespace trajan::io
