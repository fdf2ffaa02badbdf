#pragma once

// The one jerk-limited state-to-state solver of trajan (DESIGN.md, profiles/): one joint from any (q0, v0, a0) to any
// (q1, v1, a1) under |v| <= V, |a| <= A, |j| <= J, in the least time (`time_optimal_motion`) or in a given time
// (`motion_of_duration`), and the durations a joint cannot take (`blocked`), which time synchronisation must skip.
//
// Structure of the time optimum (Pontryagin with the state constraints |a| <= A, |v| <= V): bang-bang in jerk, at
// most seven phases with the jerks (j, 0, -j, 0, -j, 0, j), j = +-J, where the zero-jerk phases hold a = +-A or
// cruise at v = +-V with a = 0. Away from the velocity limit the two middle ramps merge, and the acceleration runs
// a0 -> peak p -> trough m -> a1 (p = A with a hold, m = -A with a hold, or neither). Each of these families has as
// many unknowns as equations (final v and q; the final a fixes the ramps): VEL is closed form, ACC0_ACC1 a
// quadratic, ACC0, ACC1 and NONE a quartic in the middle ramp's duration (the derivation is in the .cc), solved only
// on the range of that ramp its phase durations and limits admit. All roots of all families for both signs of j are
// verified by integrating their phases; the fastest valid one is the optimum, and the others are the ends of the
// blocked intervals of durations (Kroeger 2010, Berscheid & Kroeger 2021).
//
// A start state beyond the limits (|v0| > V, |a0| > A, or an acceleration that will carry the velocity past V before
// it can be brought to zero) is first braked into them by the fastest admissible profile (full jerk against the
// violation, then a hold at the acceleration limit); the motion then starts from the braked state. An infinite jerk
// limit gives the time-optimal trapezoid (accelerations may jump, the boundary accelerations are not kept).

#include <array>
#include <optional>

#include "trajan/profiles/joint_motion.h"

namespace trajan {

// Two durations closer than this are the same duration: a motion found for T is kept where it takes T to within it,
// and a T that close to a blocked interval's end or a family solution is that end or solution.
double duration_tolerance(double T);

// The durations a joint cannot take beyond its minimum: at most two open intervals (lower, upper), whose ends are
// family solutions' durations.
struct BlockedIntervals {
  std::array<std::array<double, 2>, 2> interval{};
  int count = 0;
  // Whether t lies inside an interval by more than 1e-9 of max(1 s, t): a duration that close to an end is that end,
  // as motion_of_duration finds and verifies it. (Compared strictly, a common duration less than 1e-9 s above a joint's
  // interval start was moved to its end, 0.99 -> 19.34 s, in a random 166-s problem: the via-state search then
  // avoided those via states, and `--verify`'s restart ended above the bound.)
  bool blocks(double t) const;
  // The smallest duration >= t that is not blocked.
  double next_feasible(double t) const;

 private:
  bool blocks(int k, double t) const;
};

// The time optimum and the blocked durations of one joint, and the durations of every valid family solution
// (ascending, the optimum first, the brake included): each is feasible exactly, the ends of blocked intervals among
// them.
struct JointTiming {
  static constexpr int kMaxSolutions = 16;
  JointMotion fastest;
  BlockedIntervals blocked;
  std::array<double, kMaxSolutions> solutions{};
  int solution_count = 0;
};

// Throws InvalidInput naming the quantity and value when a limit is not positive, the target lies beyond the limits
// (|v1| > V, |a1| > A, or a1 that must have been reached from beyond V), or the braked start cannot be held within
// the limits (only when A^2 > 4 J V, where full acceleration cannot be used).
JointTiming plan_joint_motion(const MotionState& from, const MotionState& to, const MotionLimits& limits);
JointMotion time_optimal_motion(const MotionState& from, const MotionState& to, const MotionLimits& limits);

// A motion of exactly `duration` (the braked start included), verified before it is returned: another family's
// solution of that duration; else a cruise at the velocity that takes that long between the fastest changes of
// velocity (cruise_motion.h); else one of eight one-parameter families near the optimum (four ramps, holds at a free
// acceleration level, alone or beside a hold at the limit: the .cc); else the convex combination of two motions of
// that duration whose end positions bracket q1 (two members of those families, or two time optima to other goals;
// every limit is convex in the jerk, so it holds for the combination). std::nullopt when the duration is below the
// minimum, blocked, or missed by these searches (README "Known limits").
std::optional<JointMotion> motion_of_duration(const MotionState& from, const MotionState& to,
                                              const MotionLimits& limits, double duration);
// The same with the joint's timing already planned (plan_joint_motion of the same states and limits).
std::optional<JointMotion> motion_of_duration(const MotionState& from, const MotionState& to,
                                              const MotionLimits& limits, double duration, const JointTiming& timing);
// The first of those searches alone (the cruise family after the brake), verified, without planning the joint: a
// motion found proves the duration feasible, which is all time synchronisation needs of a joint that is not the
// slowest. std::nullopt where the cruise family has none of that duration (it may still be feasible). Throws
// InvalidInput like plan_joint_motion.
std::optional<JointMotion> cruise_motion_of_duration(const MotionState& from, const MotionState& to,
                                                     const MotionLimits& limits, double duration);

}  // namespace trajan
