#pragma once

// The `trajan compare` report (issue 6): one row per profile with the report columns of DESIGN.md and, where a robot
// and a controller are given, torque and tracking figures, as CSV (the page beside it: comparison_page.h).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/core/trajectory_summary.h"

namespace trajan::io {

struct TorqueFigures {
  Eigen::VectorXd peak;   // per joint, max |tau| over the samples [N m | N]
  Eigen::VectorXd ratio;  // peak / torque limit (0 without a limit)
  Eigen::VectorXd limit;  // the torque limit (infinity: none)
};

// Against an environment (simulate.environment): SimulationSummary's force and along-surface figures.
struct ContactFigures {
  double force_rms_error = 0.0, force_max_error = 0.0;  // [N] normal force error
  double free_max_error = 0.0;                          // [m] tool error along the surface
  int contact_losses = 0;
};

struct TrackingFigures {
  Eigen::VectorXd rms_error, max_error;  // per joint, |q_desired - q| [rad | m]
  double energy = 0.0;                   // [J] integral of sum |tau qd| dt
  std::optional<ContactFigures> contact;
};

struct ComparisonRow {
  std::string profile;
  std::string status;  // ok | skipped (the problem does not suit the profile) | failed (a solver did not converge)
  std::string note;    // the reason, or the solver's status
  std::optional<TrajectorySummary> summary;  // status ok only
  std::optional<TorqueFigures> torque;
  std::optional<TrackingFigures> tracking;
};

// Whether some row was simulated against an environment.
bool has_contact_figures(const std::vector<ComparisonRow>& rows);

// Columns: profile,status,duration, per joint peak_v,peak_a,peak_j,ratio_v,ratio_a,ratio_j, max_violation, per
// joint jerk_integral, jerk_normalised (integral of (qddd / jmax)^2), rms_a; with torque per joint peak_tau,
// ratio_tau; with tracking per joint rms_error, max_error, then energy (and against an environment force_rms_error,
// force_max_error, free_max_error, contact_losses); last the note. Rows that are not ok leave
// the figures empty.
std::string comparison_csv(const std::vector<ComparisonRow>& rows, const JointLimits& limits, bool with_torque,
                           bool with_tracking);

}  // namespace trajan::io
