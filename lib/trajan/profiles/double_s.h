#pragma once

#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Double-S (jerk-limited, seven constant-jerk phases) from q0 to q1 with boundary velocities v0, v1 and zero boundary
// accelerations, under |v| <= vmax, |a| <= amax, |j| <= jmax: Biagiotti & Melchiorri 2008, §3.4.
struct DoubleSInput {
  double q0 = 0.0, q1 = 0.0;  // [rad | m]
  double v0 = 0.0, v1 = 0.0;  // [/s] boundary velocities, along the displacement or zero
  double vmax = 0.0, amax = 0.0, jmax = 0.0;
  // With v0 or v1 nonzero and amax out of reach, the book shrinks amax by this factor until the phases fit
  // (§3.4.2); 0.99 reproduces its Ex 3.11. Rest to rest never iterates: it uses the exact closed form.
  double amax_reduction = 0.99;
};

// The phase durations and limits of §3.4, in the problem's own sign (vlim, alima, alimd carry sign(q1 - q0)).
struct DoubleSProfile {
  double q0 = 0.0, q1 = 0.0, v0 = 0.0, v1 = 0.0;
  double Ta = 0.0;   // [s] acceleration phase
  double Tv = 0.0;   // [s] constant velocity phase
  double Td = 0.0;   // [s] deceleration phase
  double Tj1 = 0.0;  // [s] jerk-limited part of the acceleration phase, at each end of it
  double Tj2 = 0.0;  // [s] the same for the deceleration phase
  double vlim = 0.0, alima = 0.0, alimd = 0.0;  // velocity reached, acceleration of the two phases
  double jerk = 0.0;  // sign(q1 - q0) jmax: the jerk of the first phase
  double duration() const { return Ta + Tv + Td; }
};

// Throws InvalidInput naming the condition broken: non-positive limits, |v0| or |v1| above vmax, boundary
// velocities against the displacement, or no double-S reaching q1 (B&M (3.17): the displacement is too short to
// change the velocity from v0 to v1 within the limits).
DoubleSProfile plan_double_s(const DoubleSInput& input);

// Jerk time Tj and whole duration T of the fastest change of velocity by dv >= 0 from and to zero acceleration
// (B&M (3.19)): a triangle of acceleration (T = 2 Tj = 2 sqrt(dv / jmax)) unless amax is reached, then a trapezoid
// (Tj = amax / jmax, T = Tj + dv / amax).
std::pair<double, double> fastest_velocity_change(double dv, double amax, double jmax);

// The profile as a cubic piecewise polynomial starting at t = 0 (phases of zero length are omitted).
PiecewisePolynomial double_s(const DoubleSProfile& profile);

// A time-synchronised rest-to-rest move of several joints, as a plan: each joint's own time-optimal profile, and the
// common duration (the slowest joint's). Joint i runs its profile time-scaled by duration / joints[i].duration()
// (synchronise.h explains why that keeps every limit); joints that do not move have no profile (std::nullopt).
struct SynchronisedDoubleS {
  std::vector<std::optional<DoubleSProfile>> joints;
  double duration = 0.0;  // [s]
};
SynchronisedDoubleS plan_synchronised_double_s(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                               const JointLimits& limits);
// The plan as one piecewise polynomial starting at t = 0.
PiecewisePolynomial synchronised_double_s(const SynchronisedDoubleS& plan, const Eigen::VectorXd& q0);

}  // namespace trajan
