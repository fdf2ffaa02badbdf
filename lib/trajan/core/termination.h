#pragma once

// How a solver run ended, shared by every solver's Summary (DESIGN.md, after Ceres): the backend's own status name
// is kept in the Summary's message beside it.

namespace trajan {

enum class Termination {
  kSuccess,        // converged / reached the end
  kNoConvergence,  // stopped by an iteration, step or time bound
  kFailure,        // the backend reported an error
};

inline const char* to_string(Termination t) {
  switch (t) {
    case Termination::kSuccess: return "success";
    case Termination::kNoConvergence: return "no-convergence";
    case Termination::kFailure: return "failure";
  }
  return "unknown";
}

}  // namespace trajan
