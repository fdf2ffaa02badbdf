#pragma once

// What a user wants to know of a trajectory before running it: its duration and, per joint, the peak |v|, |a|, |j|
// and their ratios to the limits (the report columns of DESIGN.md), computed from exact extrema.

#include <Eigen/Core>
#include <string>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

struct TrajectorySummary {
  double duration = 0.0;       // [s]
  Eigen::VectorXd peak_velocity;      // max |qd_i|
  Eigen::VectorXd peak_acceleration;  // max |qdd_i|
  // max |qddd_i|; +infinity where the acceleration steps (at a break, or at an end against the boundary
  // acceleration), because there the jerk is an impulse (the notes' constraint 4). A step counts beyond
  // kContinuityTolerance (relative) plus max |qddd_i| times 16 eps of the latest time (the rounding of the breaks).
  Eigen::VectorXd peak_jerk;
  Eigen::VectorXd ratio_velocity, ratio_acceleration, ratio_jerk;  // peak / limit (0 for an infinite limit)
  // Per joint, the integral of qddd^2 over the trajectory (+infinity where the acceleration steps).
  Eigen::VectorXd jerk_integral;
  // Per joint, sqrt(integral of qdd^2 dt / duration), exact.
  Eigen::VectorXd rms_acceleration;
  // max over joints and quantities of (peak / limit - 1), or 0 when every limit holds: 0.05 = 5 % over a limit.
  double max_violation = 0.0;
};

// Boundary accelerations the trajectory continues from and into (default: rest), so that an acceleration step at
// the very start or end is seen as a jerk impulse.
TrajectorySummary summarise(const PiecewisePolynomial& trajectory, const JointLimits& limits,
                            const Eigen::VectorXd& start_acceleration, const Eigen::VectorXd& goal_acceleration);

// Fills the ratios (peak / limit) and max_violation from the peaks: the summary of a trajectory that is not a
// piecewise polynomial (profiles/linear_circular_summary.h) ends the same way.
void set_limit_ratios(TrajectorySummary& summary, const JointLimits& limits);

// Relative tolerance under which a jump in acceleration counts as continuity (rounding in the generators).
inline constexpr double kContinuityTolerance = 1e-9;

}  // namespace trajan
