#pragma once

// The `trajan compare` page (index.html, issue 17): what a reader takes in at a glance, beside report.csv, which keeps
// every figure at full precision. A bar chart of the durations (inline SVG), an overview with each profile's worst
// joint against each limit, and the per-joint peaks with units and their share of the limit; values rounded to four
// significant digits, ratios as percentages, every cell over a limit marked (class "over"), then the plots.

#include <string>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/io/comparison_report.h"

namespace trajan::io {

// `units`: the problem's (rad | deg); positions, velocities and the tracking errors are shown in them, torques in
// N m, energy in J. Plots are SVG files by name, relative to the page.
std::string comparison_html(const std::string& title, const std::vector<ComparisonRow>& rows, const JointLimits& limits,
                            const std::string& units, bool with_torque, bool with_tracking,
                            const std::vector<std::string>& plots);

// x to four significant digits, fixed-point from 1e-3 to 1e6 and scientific outside ("1.619", "114.9", "3000",
// "1.235e+07"); "inf" for infinity.
std::string rounded(double x);

}  // namespace trajan::io
