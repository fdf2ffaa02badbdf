#include "trajan/identify/identifier.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/identify/ceres_termination.h"
#include "trajan/identify/consistent_parameters.h"

namespace trajan {
namespace {

using detail::termination_of;

// ---- Least squares on the base parameters -------------------------------------------------------------------

// One joint's torque at one sample: w (tau - y . beta), with its exact (constant) Jacobian.
class TorqueResidual : public ceres::CostFunction {
 public:
  TorqueResidual(const double* y, int size, double tau, double weight) : y_(y), tau_(tau), weight_(weight) {
    mutable_parameter_block_sizes()->push_back(size);
    set_num_residuals(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int r = parameter_block_sizes()[0];
    double prediction = 0.0;
    for (int k = 0; k < r; ++k) prediction += y_[k] * parameters[0][k];
    residuals[0] = weight_ * (tau_ - prediction);
    if (jacobians && jacobians[0]) {
      for (int k = 0; k < r; ++k) jacobians[0][k] = -weight_ * y_[k];
    }
    return true;
  }

 private:
  const double* y_;
  double tau_, weight_;
};

ceres::LossFunction* make_loss(const IdentificationOptions& o) {
  switch (o.loss) {
    case IdentificationOptions::Loss::kHuber: return new ceres::HuberLoss(o.loss_scale);
    case IdentificationOptions::Loss::kCauchy: return new ceres::CauchyLoss(o.loss_scale);
    case IdentificationOptions::Loss::kNone: return nullptr;
  }
  return nullptr;
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The M-estimator with a robust loss, by Ceres: one residual block per torque. X is row-major by (sample, joint):
// row s * n + j.
Eigen::VectorXd robust_least_squares(const RowMatrix& X, const Eigen::VectorXd& tau, const Eigen::VectorXd& weights,
                                     int n, const IdentificationOptions& o, const Eigen::VectorXd& start,
                                     ceres::Solver::Summary& summary) {
  const int r = static_cast<int>(X.cols());
  Eigen::VectorXd x = start;
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (int row = 0; row < X.rows(); ++row) {
    problem.AddResidualBlock(new TorqueResidual(X.row(row).data(), r, tau[row], weights[row % n]), make_loss(o), x.data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  options.max_num_iterations = o.max_iterations;
  options.max_solver_time_in_seconds = o.max_wall_time;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.gradient_tolerance = 1e-16;
  ceres::Solve(options, &problem, &summary);
  return x;
}

// One joint's rows of the regression, reduced by Householder QR: X_j = Q_j [R_j; 0], z_j = the first rows of
// Q_j^T tau_j. Any per-joint weighting of the least-squares problem is then the small stack [R_j / sigma_j] (Golub &
// Van Loan 5.3): the 100,000-row regression is factored once, at full precision (no normal equations).
struct JointFactor {
  Eigen::MatrixXd R;
  Eigen::VectorXd z;
};

std::vector<JointFactor> factor_joints(const std::vector<Eigen::MatrixXd>& C, const std::vector<Eigen::VectorXd>& tau) {
  std::vector<JointFactor> factors(C.size());
  for (std::size_t j = 0; j < C.size(); ++j) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(C[j]);
    const int rows = static_cast<int>(std::min(C[j].rows(), C[j].cols()));
    factors[j].R = qr.matrixQR().topRows(rows).triangularView<Eigen::Upper>();
    factors[j].z = (qr.householderQ().adjoint() * tau[j]).head(rows);
  }
  return factors;
}

// The stack [R_j w_j] (and [z_j w_j]) for per-joint weights w.
Eigen::MatrixXd stacked(const std::vector<JointFactor>& f, const Eigen::VectorXd& w, Eigen::VectorXd* z = nullptr) {
  int rows = 0;
  for (const JointFactor& j : f) rows += static_cast<int>(j.R.rows());
  Eigen::MatrixXd S(rows, f.front().R.cols());
  if (z) z->resize(rows);
  int at = 0;
  for (std::size_t j = 0; j < f.size(); ++j) {
    const int k = static_cast<int>(f[j].R.rows());
    S.middleRows(at, k) = w[static_cast<int>(j)] * f[j].R;
    if (z) z->segment(at, k) = w[static_cast<int>(j)] * f[j].z;
    at += k;
  }
  return S;
}

// Which of the fitted columns does the log excite? Column-pivoted QR of the unit-norm columns of the regression
// (through its factors); a pivot below the tolerance relative to the largest leaves its column, and every later
// one, dependent on those before.
std::vector<bool> excited_columns(const std::vector<JointFactor>& f, double tolerance) {
  Eigen::MatrixXd S = stacked(f, Eigen::VectorXd::Ones(static_cast<int>(f.size())));
  const Eigen::VectorXd norms = S.colwise().norm().transpose();
  std::vector<bool> excited(S.cols(), false);
  if (norms.maxCoeff() <= 0.0) return excited;
  for (int c = 0; c < S.cols(); ++c) S.col(c) = norms[c] > 1e-12 * norms.maxCoeff() ? Eigen::VectorXd(S.col(c) / norms[c]) : Eigen::VectorXd::Zero(S.rows());
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(S);
  qr.setThreshold(tolerance);
  const Eigen::VectorXi perm = qr.colsPermutation().indices();
  for (int k = 0; k < qr.rank(); ++k) excited[perm[k]] = true;
  return excited;
}

// Weighted linear least squares through the factors: min sum_j w_j^2 |X_j x - tau_j|^2. Returns x and the
// triangular factor R_w of the weighted problem (R_w^T R_w is its normal matrix).
Eigen::VectorXd weighted_least_squares(const std::vector<JointFactor>& f, const Eigen::VectorXd& w, Eigen::MatrixXd* Rw) {
  Eigen::VectorXd z;
  const Eigen::MatrixXd S = stacked(f, w, &z);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(S);
  const int c = static_cast<int>(S.cols());
  const Eigen::MatrixXd R = qr.matrixQR().topRows(c).triangularView<Eigen::Upper>();
  const Eigen::VectorXd y = (qr.householderQ().adjoint() * z).head(c);
  if (Rw) *Rw = R;
  return R.triangularView<Eigen::Upper>().solve(y);
}

// The derivative of the robust loss at a residual of r noise sigmas (1 without one): the weight each torque
// keeps in the Gauss-Newton covariance of the M-estimator (Huber 1981).
double loss_weight(const IdentificationOptions& o, double r) {
  const double d = o.loss_scale;
  switch (o.loss) {
    case IdentificationOptions::Loss::kHuber: return std::abs(r) <= d ? 1.0 : d / std::abs(r);
    case IdentificationOptions::Loss::kCauchy: return 1.0 / (1.0 + (r / d) * (r / d));
    case IdentificationOptions::Loss::kNone: return 1.0;
  }
  return 1.0;
}

}  // namespace

void IdentificationOptions::validate() const {
  if (!(loss_scale > 0.0)) throw InvalidInput("identify loss_scale " + std::to_string(loss_scale) + " must be positive");
  if (!(prior_weight >= 0.0)) throw InvalidInput("identify prior_weight must be zero or positive");
  if (max_iterations < 1) throw InvalidInput("identify max_iterations must be at least 1");
  if (!(max_wall_time > 0.0)) throw InvalidInput("identify max_wall_time must be positive");
}


Eigen::MatrixXd predicted_torques(const Robot& robot, const BaseParameters& base, const Eigen::VectorXd& beta,
                                  const IdentificationData& data, const Eigen::VectorXd& offset) {
  Eigen::MatrixXd tau(data.q.rows(), data.q.cols());
  for (int s = 0; s < data.q.rows(); ++s) {
    const Eigen::MatrixXd Y = regressor(robot, data.q.row(s).transpose(), data.qd.row(s).transpose(), data.qdd.row(s).transpose());
    tau.row(s) = (base.regressor(Y) * beta).transpose();
    if (offset.size()) tau.row(s) += offset.transpose();
  }
  return tau;
}

std::vector<std::string> unexcited_names(const IdentificationResult& result) {
  std::vector<std::string> names;
  for (int k = 0; k < result.base.size(); ++k) {
    if (!result.excited[k]) names.push_back(result.base.names[k]);
  }
  return names;
}

IdentificationResult identify(const Robot& nominal, const IdentificationData& data, const IdentificationOptions& o) {
  o.validate();
  const int n = nominal.num_joints(), samples = static_cast<int>(data.q.rows());
  for (const Eigen::MatrixXd* m : {&data.q, &data.qd, &data.qdd, &data.tau}) {
    if (m->rows() != samples || m->cols() != n) {
      throw InvalidInput("identification data must have " + std::to_string(n) + " columns of q, qd, qdd and tau for every sample");
    }
    if (!m->allFinite()) throw InvalidInput("identification data contains a value that is not finite");
  }
  const auto started = std::chrono::steady_clock::now();
  IdentificationResult result;
  result.base = base_parameters(nominal);
  const BaseParameters& base = result.base;
  const int r = base.size(), p = kParametersPerLink * n;
  if (samples * n < 2 * r) {
    throw InvalidInput("identification needs at least " + std::to_string(2 * r) + " torque values for " +
                       std::to_string(r) + " base parameters; the log has " + std::to_string(samples * n));
  }
  const Eigen::VectorXd pi_nominal = parameter_vector(nominal);
  const Eigen::VectorXd beta_nominal = base.of(pi_nominal);
  Eigen::VectorXd offset_nominal(n);
  for (int j = 0; j < n; ++j) offset_nominal[j] = nominal.links[j].torque_offset;

  // Per joint j, the candidate columns over the log (rows: samples): every base parameter's regressor column and,
  // with torque_offset, the unit columns of the offsets (1 in joint j's own). Kept per joint, column-major, so that
  // each joint's block is factored in place.
  const int candidates = r + (o.torque_offset ? n : 0);
  std::vector<Eigen::MatrixXd> C(n, Eigen::MatrixXd::Zero(samples, candidates));
  std::vector<Eigen::VectorXd> tau(n, Eigen::VectorXd(samples));
  for (int s = 0; s < samples; ++s) {
    const Eigen::MatrixXd Y = regressor(nominal, data.q.row(s).transpose(), data.qd.row(s).transpose(), data.qdd.row(s).transpose());
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < r; ++k) C[j](s, k) = Y(j, base.independent[k]);
      // The nominal offsets are known torques when they are not estimated.
      tau[j][s] = data.tau(s, j) - (o.torque_offset ? 0.0 : offset_nominal[j]);
    }
  }
  for (int j = 0; o.torque_offset && j < n; ++j) C[j].col(r + j).setOnes();
  // Columns the log does not excite are not fitted: their parameters keep the nominal values (moved to the
  // measured side).
  const std::vector<JointFactor> all_factors = factor_joints(C, tau);
  const std::vector<bool> excited = excited_columns(all_factors, o.excitation_tolerance);
  // A base parameter that is one rotor inertia alone is not fitted when the armatures are not estimated.
  std::vector<bool> estimated = excited;
  for (int k = 0; !o.estimate_armature && k < r; ++k) {
    if (base.independent[k] % kParametersPerLink == 12 && base.K.row(k).isZero(0.0)) estimated[k] = false;
  }
  std::vector<int> fitted_columns;
  for (int c = 0; c < candidates; ++c) {
    if (estimated[c]) fitted_columns.push_back(c);
  }
  const int fitted = static_cast<int>(fitted_columns.size());
  Eigen::VectorXd fixed_part = Eigen::VectorXd::Zero(candidates);  // the nominal values of what is not fitted
  for (int c = 0; c < candidates; ++c) {
    if (!estimated[c]) fixed_part[c] = c < r ? beta_nominal[c] : offset_nominal[c - r];
  }
  // Every candidate's value: the fitted x where fitted, the fixed part elsewhere.
  const auto values = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd v = fixed_part;
    for (int k = 0; k < fitted; ++k) v[fitted_columns[k]] = x[k];
    return v;
  };
  const auto residuals = [&](const Eigen::VectorXd& x) {
    const Eigen::VectorXd v = values(x);
    std::vector<Eigen::VectorXd> e(n);
    for (int j = 0; j < n; ++j) e[j] = tau[j] - C[j] * v;
    return e;
  };

  // Pass 1: unweighted, for the noise of each joint; pass 2: weighted by 1 / sigma_j.
  const bool robust = o.loss != IdentificationOptions::Loss::kNone;
  // The fitted columns' factors: Q_j^T C_j's fitted columns = R_j's, Q_j^T (tau_j - C_j fixed) = z_j - R_j fixed.
  std::vector<JointFactor> factors(n);
  for (int j = 0; j < n; ++j) {
    factors[j].R.resize(all_factors[j].R.rows(), fitted);
    for (int k = 0; k < fitted; ++k) factors[j].R.col(k) = all_factors[j].R.col(fitted_columns[k]);
    factors[j].z = all_factors[j].z - all_factors[j].R * fixed_part;
  }
  // The robust M-estimator works on every torque: the fitted columns and the measured side, row s * n + j.
  RowMatrix X;
  Eigen::VectorXd measured;
  if (robust) {
    X.resize(samples * n, fitted);
    measured.resize(samples * n);
    for (int j = 0; j < n; ++j) {
      const Eigen::VectorXd m = tau[j] - C[j] * fixed_part;
      for (int s = 0; s < samples; ++s) {
        for (int k = 0; k < fitted; ++k) X(s * n + j, k) = C[j](s, fitted_columns[k]);
        measured[s * n + j] = m[s];
      }
    }
  }
  Eigen::VectorXd first = weighted_least_squares(factors, Eigen::VectorXd::Ones(n), nullptr);
  ceres::Solver::Summary ceres_summary;
  if (robust) first = robust_least_squares(X, measured, Eigen::VectorXd::Ones(n), n, o, first, ceres_summary);
  const std::vector<Eigen::VectorXd> residual = residuals(first);
  Eigen::VectorXd sigma(n);
  for (int j = 0; j < n; ++j) {
    if (robust) {  // 1.4826 x median absolute deviation: the noise level that outliers do not inflate
      std::vector<double> e(residual[j].data(), residual[j].data() + samples);
      for (double& x : e) x = std::abs(x);
      std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
      sigma[j] = 1.4826 * e[e.size() / 2];
    } else {
      sigma[j] = std::sqrt(residual[j].squaredNorm() / std::max(1, samples - fitted / n));
    }
    // Exact data (simulated, noise-free) leaves only rounding: keep the weights finite and the joints comparable.
    sigma[j] = std::max(sigma[j], 1e-9 * std::max(1.0, data.tau.col(j).cwiseAbs().maxCoeff()));
  }
  Eigen::MatrixXd Rw;
  Eigen::VectorXd estimate = weighted_least_squares(factors, sigma.cwiseInverse(), &Rw);
  IdentificationSummary& summary = result.summary;
  if (robust) {
    estimate = robust_least_squares(X, measured, sigma.cwiseInverse(), n, o, estimate, ceres_summary);
    summary.iterations = static_cast<int>(ceres_summary.iterations.size());
    summary.termination = termination_of(ceres_summary);
    summary.message = "Ceres " + ceres_summary.BriefReport();
  } else {
    summary.termination = Termination::kSuccess;
    summary.message = "weighted linear least squares (Householder QR)";
  }
  summary.noise_sigma = sigma;

  // The information matrix of the weighted problem at the solution, each torque weighted by the robust loss's
  // derivative there (Huber 1981); its inverse is the covariance.
  Eigen::MatrixXd information;
  if (robust) {
    const Eigen::VectorXd final_residual = measured - X * estimate;
    information = Eigen::MatrixXd::Zero(fitted, fitted);
    for (int row = 0; row < X.rows(); ++row) {
      const double s_j = sigma[row % n];
      information.selfadjointView<Eigen::Lower>().rankUpdate(X.row(row).transpose() / s_j,
                                                             loss_weight(o, final_residual[row] / s_j));
    }
    information = information.selfadjointView<Eigen::Lower>();
  } else {
    information = Rw.transpose() * Rw;
  }
  const Eigen::VectorXd singular = Eigen::JacobiSVD<Eigen::MatrixXd>(Rw).singularValues();
  summary.condition_number = singular.maxCoeff() / std::max(singular.minCoeff(), 1e-300);
  // Standard deviations: sqrt(diag(information^-1)), on the unit-diagonal scaling for accuracy.
  const Eigen::VectorXd scale = information.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(scale.asDiagonal() * information * scale.asDiagonal());
  const Eigen::VectorXd std = (scale.asDiagonal() * ldlt.solve(Eigen::MatrixXd::Identity(fitted, fitted)) *
                               scale.asDiagonal()).diagonal().cwiseMax(0.0).cwiseSqrt();

  // Back to every base parameter and offset: the estimates where excited, the nominal values elsewhere.
  const Eigen::VectorXd value = values(estimate);
  Eigen::VectorXd value_std = Eigen::VectorXd::Constant(candidates, NAN);
  for (int k = 0; k < fitted; ++k) value_std[fitted_columns[k]] = std[k];
  result.beta = value.head(r);
  result.beta_std = value_std.head(r);
  result.excited.assign(estimated.begin(), estimated.begin() + r);
  result.offset = o.torque_offset ? Eigen::VectorXd(value.tail(n)) : offset_nominal;
  result.offset_std = o.torque_offset ? Eigen::VectorXd(value_std.tail(n)) : Eigen::VectorXd::Zero(n);
  std::string not_excited;
  for (int c = 0; c < candidates; ++c) {
    if (!excited[c]) not_excited += (not_excited.empty() ? "" : ", ") + (c < r ? base.names[c] : "offset" + std::to_string(c - r + 1));
  }

  // A physically consistent full set whose torques on this log are nearest the estimate's: |U (B pi - beta)|^2
  // over the excited base parameters, U^T U their block of the information matrix (offsets held at the estimate).
  std::vector<int> excited_base;
  for (int k = 0; k < fitted; ++k) {
    if (fitted_columns[k] < r) excited_base.push_back(k);
  }
  const int e = static_cast<int>(excited_base.size());
  Eigen::MatrixXd G_bb(e, e), B_e(e, p);
  Eigen::VectorXd beta_e(e);
  const Eigen::MatrixXd B = base.map();
  for (int a = 0; a < e; ++a) {
    for (int b = 0; b < e; ++b) G_bb(a, b) = information(excited_base[a], excited_base[b]);
    B_e.row(a) = B.row(fitted_columns[excited_base[a]]);
    beta_e[a] = estimate[excited_base[a]];
  }
  const ConsistentSet set = consistent_parameters(nominal, B_e, beta_e, G_bb,
                                                {o.prior_weight, o.estimate_armature, o.max_iterations, o.max_wall_time});
  result.pi = set.pi;
  summary.iterations += set.iterations;
  result.identified = with_parameters(nominal, result.pi);
  result.pi = parameter_vector(result.identified);  // what the file holds, to the last bit
  for (int j = 0; j < n; ++j) result.identified.links[j].torque_offset = result.offset[j];
  if (o.physically_consistent) {
    result.beta = base.of(result.pi);
    summary.termination = set.termination;
    summary.message = set.message;
  } else if (set.termination != Termination::kSuccess) {
    summary.message += "; " + set.message;
  }
  if (!not_excited.empty()) summary.message += "; not excited by this log, kept at the nominal values: " + not_excited;
  // The fit's residuals with the reported values (the consistent set's in physically_consistent mode).
  Eigen::VectorXd reported(fitted);
  for (int k = 0; k < fitted; ++k) {
    const int c = fitted_columns[k];
    reported[k] = c < r ? result.beta[c] : result.offset[c - r];
  }
  const std::vector<Eigen::VectorXd> fit_residual = residuals(reported);
  // How far the written set's torques are from the estimate's on this log (zero where it is realisable).
  const Eigen::VectorXd reported_values = values(reported);
  Eigen::VectorXd file_values = reported_values;
  file_values.head(r) = base.of(result.pi);
  summary.file_deviation.resize(n);
  for (int j = 0; j < n; ++j) {
    summary.file_deviation[j] = (C[j] * (file_values - reported_values)).norm() / std::max(tau[j].norm(), 1e-300);
  }
  summary.residual_rms.resize(n);
  for (int j = 0; j < n; ++j) summary.residual_rms[j] = fit_residual[j].squaredNorm();
  summary.residual_rms = (summary.residual_rms / samples).cwiseSqrt();
  summary.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace trajan
