#pragma once

// Double-S through via points, the notes' "linear with S (double S) blends, 3-2-3-1-3-2-3" and "double S with via
// points (similar to LFPB with via points)": straight lines in joint space between corners, joined at every corner by
// a jerk-limited velocity change (3-2-3: a jerk ramp, constant acceleration, a jerk ramp back) centred on it.
//
// Like LFPB's parabolic blends, a blend cuts its corner: the trajectory passes *near* a via point, not through it. A
// blend of duration D centred on the corner time c changes the velocity from v_in to v_out symmetrically, so the two
// lines still meet at (c, q_k) and the blend leaves on the next line exactly; at c it is off the via point by
//   e = integral over [c - D/2, c] of (v(t) - v_in) dt,  with |e| between |v_out - v_in| D / 12 (a triangle of
// acceleration) and |v_out - v_in| D / 8 (a rectangle, LFPB's parabola).
// The start and goal are corners too: the virtual lines before the start and after the goal run at the boundary
// velocities (at rest: hold q_0 and q_n), so the trajectory starts at q_0 and ends at q_n with the given velocities
// and zero acceleration.
//
// Timing, all joints synchronised: every joint shares the corner times c_k and blend durations D_k. The line
// durations h_k = c_{k+1} - c_k start at the velocity limit's minimum, max_i |dq_ki| / vmax_i; each D_k is the
// slowest joint's fastest velocity change (B&M (3.19)); where two blends would overlap (h_k < (D_k + D_{k+1}) / 2)
// the line is lengthened, which lowers its velocities, and the blends are re-planned until none overlaps. Every joint
// runs each blend in the common D_k with its own, gentler, acceleration pulse. Limits therefore hold on the
// continuous trajectory by construction: |v| <= vmax on the lines and monotone in the blends, |a| <= amax and
// |j| <= jmax in the pulses. The result is not time-optimal (trajan optimise is), but it never stops at a via point.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

struct DoubleSViaPointPlan {
  std::vector<double> corner_times;     // c_0 .. c_n: where the lines meet, the blend centres [s]
  std::vector<double> blend_durations;  // D_0 .. D_n [s]
  Eigen::MatrixXd corners;              // (waypoints x joints): q_k at via points; at the ends q_0 + v_s D_0 / 2 and
                                        // q_n - v_g D_n / 2, where the boundary lines meet the first and last line
  Eigen::MatrixXd line_velocities;      // (segments x joints): v_k from corner k to k + 1 [/s]
  Eigen::VectorXd start_velocity, goal_velocity;  // [/s]
  double duration() const { return corner_times.back() + blend_durations.back() / 2.0; }
};

// q: (waypoints x joints), at least two rows. Limits must be finite and positive; |v_s|, |v_g| <= vmax. Throws
// InvalidInput naming the joint otherwise.
DoubleSViaPointPlan plan_double_s_via_points(const Eigen::MatrixXd& q, const JointLimits& limits,
                                             const Eigen::VectorXd& start_velocity,
                                             const Eigen::VectorXd& goal_velocity);

// The plan as a cubic piecewise polynomial from t = 0 (C2: position, velocity and acceleration continuous).
PiecewisePolynomial double_s_via_points(const DoubleSViaPointPlan& plan, const JointLimits& limits);

}  // namespace trajan
