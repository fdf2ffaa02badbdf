#pragma once

#include <cstddef>

#include "trajan/core/trajectory_summary.h"
#include "trajan/profiles/problem.h"

namespace trajan::cli {

// The human summary of a joint trajectory on stdout: duration, samples, and per joint the peaks and their share of
// the limits, in the problem's units; task_space: per axis of R^n (linear-circular), in the waypoints' units.
void print_joint_summary(const Problem& p, const TrajectorySummary& s, std::size_t samples, bool task_space = false);

}  // namespace trajan::cli
