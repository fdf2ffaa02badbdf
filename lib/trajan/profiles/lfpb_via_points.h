#pragma once

#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// The notes' LFPB through via points (5.1.5)-(5.1.7), one joint. Waypoints q_0 .. q_n at times t_0 .. t_n (n >= 2;
// n = 1 is plain LFPB). The trajectory starts and ends at rest on q_0 and q_n exactly; the straight lines pass
// through every via point at its time, and the parabolic blend centred there cuts the corner, missing q_k by
// |qdd_k| t_bk^2 / 8.
struct LfpbViaPointsPlan {
  std::vector<double> blend_acceleration;  // qdd_k at waypoint k (signed), n + 1 entries
  std::vector<double> blend_duration;      // t_bk, n + 1 entries (start and goal blends lie inside their segment)
  std::vector<double> linear_velocity;     // qd_{k,k+1}, n entries
  std::vector<double> linear_duration;     // t_{k,k+1}, n entries
};

// Throws InvalidInput when the blend acceleration is too low: the first or last blend cannot reach its line
// (negative square root in (5.1.6)/(5.1.7)) or neighbouring blends overlap (a negative linear duration).
LfpbViaPointsPlan plan_lfpb_via_points(const std::vector<double>& times, const std::vector<double>& q,
                                       double blend_acceleration);
PiecewisePolynomial lfpb_via_points(const std::vector<double>& times, const std::vector<double>& q,
                                    double blend_acceleration);
// The same plan with the blend at waypoint k lasting t_b[k] instead (the line velocities from (5.1.5)-(5.1.7) solved
// for them, each blend's acceleration = its velocity change / t_b). Throws InvalidInput when an end blend is not
// positive or neighbouring blends overlap.
LfpbViaPointsPlan plan_lfpb_via_points_with_blend_durations(const std::vector<double>& times,
                                                            const std::vector<double>& q,
                                                            const std::vector<double>& blend_durations);

// The plan's lines joined by blends of the plan's durations: parabolic (LFPB), or the quintic from (q, v_in, 0) to
// (q', v_out, 0), which covers the same displacement (linear_quintic.h).
enum class BlendShape { kParabolic, kQuintic };
PiecewisePolynomial lines_and_blends(const std::vector<double>& times, const std::vector<double>& q,
                                     const LfpbViaPointsPlan& plan, BlendShape shape);

// Two waypoints as one move through their midpoint at half time: both segments share one velocity, so the blend
// there has no velocity change and the end blends are plain LFPB's ((5.1.6) with h / 2 over T / 2).
void through_midpoint(std::vector<double>& times, std::vector<double>& q);
// Lines and blends of one given duration (two waypoints through their midpoint, where no blend is needed).
PiecewisePolynomial lines_and_blends_of_duration(std::vector<double> times, std::vector<double> q,
                                                 double blend_duration, BlendShape shape);

}  // namespace trajan
