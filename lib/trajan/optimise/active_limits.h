#pragma once

// The structure of a min-time optimum (issue 14): per segment, which joint is slowest (its own time optimum over the
// segment, for the via states the trajectory passes, is the segment's duration) and which limits each joint
// reaches. A joint that reaches none of them is not what bounds the time.

#include <array>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

struct SegmentLimits {
  double duration;                            // [s]
  int slowest_joint;                          // 0-based
  std::vector<std::array<bool, 3>> reached;  // per joint: |v| = V, |a| = A, |j| = J somewhere (within 1e-6 relative)
};

// The trajectory passes the problem's waypoints at breaks (optimise() results do); every limit is finite.
std::vector<SegmentLimits> active_limits(const PiecewisePolynomial& trajectory, const Problem& problem);

}  // namespace trajan::optimise
