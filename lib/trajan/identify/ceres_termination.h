#pragma once

// Ceres's termination types on trajan's one enum (DESIGN.md, conventions); Ceres's own report goes in the message.
// Internal to identify.

#include <ceres/ceres.h>

#include "trajan/core/termination.h"

namespace trajan::detail {

inline Termination termination_of(const ceres::Solver::Summary& s) {
  if (s.termination_type == ceres::CONVERGENCE || s.termination_type == ceres::USER_SUCCESS) return Termination::kSuccess;
  if (s.termination_type == ceres::NO_CONVERGENCE) return Termination::kNoConvergence;
  return Termination::kFailure;
}

}  // namespace trajan::detail
