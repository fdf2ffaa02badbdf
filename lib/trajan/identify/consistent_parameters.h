#pragma once

// A physically consistent full parameter set pi for a base-parameter estimate: every link's pseudo-inertia
// J = [Sigma h; h^T m] positive semi-definite (Wensing, Kim & Slotine 2017), by the log-Cholesky parametrisation
// J = U U^T (Rucker & Wensing 2022), friction and armature non-negative. It is fitted to the estimate in the log's
// information metric, |U (B pi - beta)|^2 with U^T U the information matrix: the consistent set whose torques on the
// log are nearest the estimate's, equal to them where the estimate is physically realisable.
//  1. Levenberg-Marquardt (Ceres) with each base parameter relative to its size, the nominal robot as a prior on
//     what the log leaves open (prior_weight times the least-determined direction the data fixes);
//  2. from there, Gauss-Newton steps of least norm within the consistent sets onto B pi = beta (exact where
//     realisable), else Levenberg-Marquardt in the information metric.
// The set returned survives a robot file's (mass, centre of mass, inertia about it) form exactly.

#include <Eigen/Core>
#include <string>

#include "trajan/core/termination.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct ConsistentFitOptions {
  double prior_weight = 1e-6;     // weight of |pi - pi_nominal|^2 relative to the least-determined direction (>= 0)
  bool estimate_armature = true;  // false: the rotor inertias stay the nominal robot's
  int max_iterations = 1000;      // Ceres iterations per solve
  double max_wall_time = 600.0;   // [s] per Ceres solve
};

struct ConsistentSet {
  Eigen::VectorXd pi;  // parameter_vector order
  Termination termination = Termination::kFailure;
  std::string message;  // how it was found, with Ceres's report
  int iterations = 0;
};

// B (e x 13 n): the estimated base parameters as combinations of pi; beta (e) their estimate; information (e x e)
// their information matrix on the log.
ConsistentSet consistent_parameters(const Robot& nominal, const Eigen::MatrixXd& B, const Eigen::VectorXd& beta,
                                    const Eigen::MatrixXd& information, const ConsistentFitOptions& options);

// Is every link's pseudo-inertia positive semi-definite (with tolerance relative to its size), and are friction and
// armature non-negative?
bool physically_consistent(const Eigen::VectorXd& pi, int num_joints);

}  // namespace trajan
