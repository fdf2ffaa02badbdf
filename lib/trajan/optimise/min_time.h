#pragma once

// Minimum time through via points under per-joint |v|, |a|, |j| limits (issue 3). Jerk-limited time optima are
// bang-bang in jerk, so each joint's motion over each segment is written as constant-jerk phases of jerk +-J whose
// durations are the NLP variables (the cruise family of profiles/jerk_limited_motion.h):
//
//   start part: pulse of acceleration (ramp u1, hold w1, ramp back), opposite pulse (u2, w2)  -> cruise velocity
//   cruise for tc at zero acceleration
//   end part:   the same two pulses, written for the mirrored move y(s) = -q(T - s)
//
//   minimise sum_k T_k  over T_k, the via velocities and the nine phase variables per segment and joint,
//   subject to, per segment and joint: velocity, displacement and duration (= T_k) met (three equalities), |v| <= V
//   at the three instants where the acceleration is zero (the velocity's only extrema), |a| <= A as bounds on the
//   ramp durations; |j| = J in every ramp by construction.
//
// Every function is a polynomial in the variables (no root finding, no kinks), with exact derivatives by ceres::Jet.
// Limits hold on the continuous trajectory by construction, and the time-optimal structure is represented exactly:
// the single-segment optimum is the solver's (profiles/jerk_limited_motion.h; B&M Ex 3.11, 3.12). Via points are
// passed at zero acceleration (the pulse order would otherwise be a discrete choice); the seed is the cruise
// family's fastest member for the slowest joint of each segment, the others slowed to it.

#include <memory>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/optimise/nlp.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/profiles/problem.h"

namespace trajan::optimise {

// Throws InvalidInput, naming the waypoint, joint and value, unless every limit is finite and positive and every
// given boundary or via state lies within them, via accelerations zero, (an acceleration whose unavoidable velocity overshoot
// v + a|a| / (2J) exceeds V included), and, without waypoint times, no waypoint repeats the one before it where
// neither has a nonzero velocity or acceleration (a segment that can take no time).
void check_jerk_limited_problem(const Problem& problem);

// The NLP, started from `seed`'s durations (raised where its states need longer, so the start is feasible) and via
// velocities. Waypoint times, where the problem gives them, fix the durations.
std::unique_ptr<Nlp> min_time_nlp(const Problem& problem, const WaypointStates& seed);

// The trajectory of a point x of that NLP (each segment started exactly on its waypoint).
PiecewisePolynomial min_time_trajectory(const Nlp& nlp, const Eigen::VectorXd& x);
// Its durations and waypoint states (via accelerations zero): exact, where the trajectory meets each via point only
// within the NLP's tolerance (a 110 rad excursion under A = 0.026 missed its goal by 4.8e-9 rad).
WaypointStates min_time_states(const Nlp& nlp, const Eigen::VectorXd& x);

// The jerk-limited trajectory through the waypoints with these states: per segment the joints' time-synchronised
// motions of profiles/synchronised_motion.h, of the segment's duration raised to the slowest joint's optimum. Throws
// InvalidInput naming the segment when that duration is blocked for a joint (it would have to take longer).
PiecewisePolynomial jerk_limited_trajectory(const Problem& problem, const WaypointStates& states);

// Zero velocity and acceleration at every via point and each segment as long as its slowest joint needs: the
// default seed (the
// time-synchronised double-S stopping at every via point; given via states are kept).
WaypointStates stopping_states(const Problem& problem);

}  // namespace trajan::optimise
