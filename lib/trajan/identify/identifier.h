#pragma once

// Dynamic parameter identification, tau = Y(q, qd, qdd) pi (+ offset) (the notes' Property 2):
//  1. least squares on the base parameters beta (Y pi = Y_B beta), each joint's residuals weighted by its torque
//     noise sigma_j, estimated from the residuals of a first, unweighted fit (with a robust loss, from their median
//     absolute deviation). Without a robust loss both passes are linear least squares, solved on the per-joint Gram
//     matrices; with one (Huber, Cauchy) Ceres solves the M-estimator. Standard deviations from the (loss-weighted)
//     Gauss-Newton covariance. A base parameter that this log does not excite (its column is dependent on the
//     others in the log's regressor, e.g. a joint that never moves) is named and not estimated: it keeps the
//     nominal robot's value.
//  2. a physically consistent full parameter set fitted to that estimate in the log's information metric
//     (consistent_parameters.h): the consistent set whose torques on this log are nearest the estimate's, equal
//     where the estimate is physically realisable. In physically_consistent mode the reported estimate is then the
//     consistent set's own, B pi.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "trajan/core/termination.h"
#include "trajan/identify/base_parameters.h"
#include "trajan/identify/consistent_parameters.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct IdentificationData {
  Eigen::MatrixXd q, qd, qdd, tau;  // rows: samples, columns: joints
};

struct IdentificationOptions {
  enum class Loss { kNone, kHuber, kCauchy };
  Loss loss = Loss::kNone;
  double loss_scale = 2.0;             // where the robust loss bends, in units of the joint's noise sigma (> 0)
  bool physically_consistent = false;  // estimate the full consistent set from the torques (else base LS)
  double prior_weight = 1e-6;          // weight of |pi - pi_nominal|^2 against the data term (>= 0)
  bool torque_offset = false;          // estimate a constant torque offset per joint (else the nominal's are kept)
  bool estimate_armature = true;       // false: keep the nominal rotor inertias (torques measured on the link side,
                                       // by joint torque sensors, do not contain them)
  double excitation_tolerance = 1e-8;  // a base column whose pivot (unit-norm columns) is below this fraction of
                                       // the largest is not excited by the log
  int max_iterations = 1000;           // Ceres iterations per solve (the consistent fit may need hundreds)
  double max_wall_time = 600.0;        // [s] per Ceres solve; beyond it Ceres stops and says so
  void validate() const;
};

struct IdentificationSummary {
  Termination termination = Termination::kFailure;
  std::string message;                // Ceres's own report of the last solve
  int iterations = 0;
  double wall_time = 0.0;             // [s]
  double condition_number = 0.0;      // of the noise-weighted base regressor
  Eigen::VectorXd noise_sigma;        // per joint, estimated torque noise
  Eigen::VectorXd residual_rms;       // per joint, of the final fit (unweighted)
  Eigen::VectorXd file_deviation;     // per joint, RMS of (consistent set - estimate) torques on the log / torque RMS:
                                      // 0 where the estimate is physically realisable (and in consistent mode)
};

struct IdentificationResult {
  BaseParameters base;
  Eigen::VectorXd beta, beta_std;  // base parameter estimates and standard deviations (NaN where not excited)
  std::vector<bool> excited;       // per base parameter: estimated from this log (else the nominal value: not
                                   // excited, or a rotor inertia with estimate_armature false)
  Eigen::VectorXd offset, offset_std;  // per joint torque offsets (zero unless torque_offset)
  Eigen::VectorXd pi;              // a physically consistent full set (parameter_vector order)
  Robot identified;                // the nominal robot with pi and the torque offsets
  IdentificationSummary summary;
};

// Throws InvalidInput for data of the wrong shape or non-finite values (with the row and column).
IdentificationResult identify(const Robot& nominal, const IdentificationData& data, const IdentificationOptions& options);

// Names of the base parameters the log does not excite (empty when it excites all).
std::vector<std::string> unexcited_names(const IdentificationResult& result);

// Predicted torques of the base model (plus the offsets, when given) for each sample (rows).
Eigen::MatrixXd predicted_torques(const Robot& robot, const BaseParameters& base, const Eigen::VectorXd& beta,
                                  const IdentificationData& data, const Eigen::VectorXd& offset = {});


}  // namespace trajan
