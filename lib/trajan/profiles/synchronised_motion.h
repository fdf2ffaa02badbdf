#pragma once

// Several joints moved state to state by the jerk-limited solver (jerk_limited_motion.h), finishing together.
//
// Time synchronisation: the common duration is the smallest T >= max_i T_i* (and >= a given minimum) that lies in no
// joint's blocked intervals; each joint then takes the motion that reaches its target exactly at T. Phase
// synchronisation (every joint on the straight line q0 + (q1 - q0) s(t) of joint space) is possible when every
// boundary velocity and acceleration lies along q1 - q0 with the same ratios and no joint needs braking: one motion
// s(t) from 0 to 1 under the tightest of the scaled limits (V_i / |h_i|, ...) serves all joints. Where it is not
// possible, `phase` falls back to time synchronisation and says so in `phase_synchronised`.

#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/jerk_limited_motion.h"

namespace trajan {

enum class Synchronisation { time, phase };

struct SynchronisationOptions {
  Synchronisation mode = Synchronisation::time;
  double minimum_duration = 0.0;  // [s]
};

struct SynchronisedMotion {
  std::vector<JointMotion> joints;  // each of `duration`
  double duration = 0.0;            // [s]
  bool phase_synchronised = false;
  // False where a joint's fixed-duration search missed the smallest common duration and T was raised past it by a
  // search (README "Known limits"): the duration is then feasible but may not be the smallest. (Phase synchronised:
  // the smallest along the straight line, which can exceed the smallest time-synchronised duration.)
  bool smallest = true;
};

// Throws InvalidInput naming the joint (from 1) for any bad limit or boundary state (jerk_limited_motion.h), or a
// mismatch of sizes. Only the likely slowest joint is planned (plan_joint_motion) to start with; any other joint
// takes the cruise family's motion of the common duration where it has one (cruise_motion_of_duration), which proves
// that duration feasible for it, and is planned only where it has none. A joint whose own optimum is the common
// duration (a tie) then takes the cruise family's member of that duration: its optimum within rounding.
SynchronisedMotion synchronise_motions(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
                                       const std::vector<MotionLimits>& limits,
                                       const SynchronisationOptions& options = {});
// The same with every joint's timing planned already (plan_joint_motion of the same states and limits): a joint
// whose optimum is the common duration takes exactly its optimum. The min-time optimiser's trajectories are built
// this way, so that they do not depend on which joint a synchronisation planned first.
SynchronisedMotion synchronise_planned_motions(const std::vector<MotionState>& from, const std::vector<MotionState>& to,
                                               const std::vector<MotionLimits>& limits, std::vector<JointTiming> timing,
                                               const SynchronisationOptions& options = {});
// The least common duration of joints with these timings (plan_joint_motion): at least minimum_duration and every
// joint's optimum, in no joint's blocked intervals. Time synchronisation starts from it.
double least_common_duration(const std::vector<JointTiming>& timing, double minimum_duration = 0.0);

// The motions as one piecewise cubic from t = 0: each joint's phases, on the union of the joints' breaks.
PiecewisePolynomial motion_polynomial(const SynchronisedMotion& motion);
// One joint's motion as a one-joint piecewise cubic from t = 0. Both throw InvalidInput for a motion of zero duration.
PiecewisePolynomial motion_polynomial(const JointMotion& motion);

}  // namespace trajan
