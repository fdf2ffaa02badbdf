#pragma once

// A pose problem's trajectory, as `trajan generate` and the Python module make it (issue 5): se3-cubic and
// se3-quintic (the position by a spline, the orientation by the SO(3) cubic), se3-screw (canonical coordinates),
// frenet (the orientation riding on the path) and tool-axis (frames by parallel transport of the tool axes). The
// samples are checked before they are returned (finite, unit quaternions, first and last positions): a failure is
// a std::logic_error, a bug in trajan.

#include <optional>
#include <string>

#include "trajan/core/trajectory_summary.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/lie/se3_trajectory.h"

namespace trajan::io {

struct GeneratedPoses {
  PoseSamples samples;
  // The position's summary from exact extrema (x, y, z as joints, no limits); none for se3-screw, whose positions
  // are not polynomials.
  std::optional<TrajectorySummary> position_summary;
  std::optional<double> sampled_peak_speed;  // se3-screw: the tool speed's peak over the samples [m/s]
  std::string orientation;  // how the orientation was made where it is not the poses' quaternions; else empty
};

// Throws InvalidInput for a profile that does not suit the problem (a pose without a quaternion, except tool-axis).
GeneratedPoses generate_poses(const PoseProblem& problem);

}  // namespace trajan::io
