#pragma once

// The joint-space profiles by name, as `trajan generate --profile NAME` and the problem's `profile:` field use them.

#include <functional>
#include <string>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/problem.h"

namespace trajan {

struct ProfileInfo {
  std::string name;
  std::string description;  // one line for --list-profiles
  std::function<PiecewisePolynomial(const Problem&)> generate;
  bool passes_via_points = true;    // false: approximates them (LFPB's blends cut the corners)
  bool keeps_end_velocities = true;  // false: chooses them (natural and periodic splines)
};

const std::vector<ProfileInfo>& joint_profiles();

// Throws InvalidInput listing the known names when `name` is not one.
const ProfileInfo& find_profile(const std::string& name);

// The problem's trajectory by its `profile`. Validates the problem first; throws InvalidInput when the profile cannot
// honour what the problem gives (e.g. via velocities for a profile that chooses them itself, or no times for LFPB).
// The result is verified before it is returned (generate, then check): it starts and ends on the start and goal
// with their velocities, passes every via point at a break, at its time when times are given; a generator bug
// surfaces as std::logic_error, never as a wrong file.
PiecewisePolynomial generate(const Problem& problem);

}  // namespace trajan
