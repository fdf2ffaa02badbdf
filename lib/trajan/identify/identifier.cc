#include "trajan/identify/identifier.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/regressor.h"

namespace trajan {
namespace {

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

struct LeastSquares {
  Eigen::VectorXd beta;
  ceres::Solver::Summary summary;
};

// YB is row-major by (sample, joint): row s * n + j.
LeastSquares base_least_squares(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& YB,
                                const Eigen::VectorXd& tau, const Eigen::VectorXd& weights, int n,
                                const IdentificationOptions& o, const Eigen::VectorXd& start, bool robust) {
  const int r = static_cast<int>(YB.cols());
  LeastSquares ls{start, {}};
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  for (int row = 0; row < YB.rows(); ++row) {
    problem.AddResidualBlock(new TorqueResidual(YB.row(row).data(), r, tau[row], weights[row % n]),
                             robust ? make_loss(o) : nullptr, ls.beta.data());
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  options.max_num_iterations = o.max_iterations;
  options.max_solver_time_in_seconds = o.max_wall_time;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.gradient_tolerance = 1e-16;
  ceres::Solve(options, &problem, &ls.summary);
  return ls;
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

// ---- Physically consistent parameters (log-Cholesky) ------------------------------------------------------------

constexpr int kTheta = kParametersPerLink;  // 10 log-Cholesky entries + 3 square roots (fv, fc, Ia) per link

// pi of one link from theta: J = U U^T, U = e^alpha [e^d1 s12 s13 t1; 0 e^d2 s23 t2; 0 0 e^d3 t3; 0 0 0 1].
template <typename T>
void link_parameters(const T* th, T* pi) {
  using std::exp;
  const T e = exp(th[0]);
  Eigen::Matrix<T, 4, 4> U;
  U << exp(th[1]), th[4], th[5], th[7], T(0.0), exp(th[2]), th[6], th[8], T(0.0), T(0.0), exp(th[3]), th[9],
      T(0.0), T(0.0), T(0.0), T(1.0);
  U *= e;
  const Eigen::Matrix<T, 4, 4> J = U * U.transpose();
  const Eigen::Matrix<T, 3, 3> Sigma = J.template topLeftCorner<3, 3>();
  const Eigen::Matrix<T, 3, 3> I = Sigma.trace() * Eigen::Matrix<T, 3, 3>::Identity() - Sigma;  // I_o
  pi[0] = J(3, 3);
  pi[1] = J(0, 3), pi[2] = J(1, 3), pi[3] = J(2, 3);
  pi[4] = I(0, 0), pi[5] = I(0, 1), pi[6] = I(0, 2), pi[7] = I(1, 1), pi[8] = I(1, 2), pi[9] = I(2, 2);
  for (int k = 10; k < 13; ++k) pi[k] = th[k] * th[k];
}

Eigen::Matrix4d pseudo_inertia(const Eigen::VectorXd& pi, int link) {
  const Eigen::VectorXd x = pi.segment<kParametersPerLink>(kParametersPerLink * link);
  Eigen::Matrix3d I;
  I << x[4], x[5], x[6], x[5], x[7], x[8], x[6], x[8], x[9];
  Eigen::Matrix4d J;
  J.topLeftCorner<3, 3>() = 0.5 * I.trace() * Eigen::Matrix3d::Identity() - I;
  J.block<3, 1>(0, 3) = x.segment<3>(1);
  J.block<1, 3>(3, 0) = x.segment<3>(1).transpose();
  J(3, 3) = x[0];
  return J;
}

// theta of the nearest consistent set to pi (a pseudo-inertia that is not positive definite is lifted until it is).
Eigen::VectorXd theta_of(const Eigen::VectorXd& pi, int n) {
  Eigen::VectorXd theta(kTheta * n);
  for (int i = 0; i < n; ++i) {
    Eigen::Matrix4d J = pseudo_inertia(pi, i);
    const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(J).eigenvalues().minCoeff();
    const double floor = 1e-6 * std::max(1e-3, J.trace());
    if (lowest < floor) J += (floor - lowest) * Eigen::Matrix4d::Identity();
    // U U^T = J with U upper triangular: the Cholesky factor of the index-reversed matrix, reversed back.
    const Eigen::Matrix4d P = Eigen::Matrix4d::Identity().rowwise().reverse();
    const Eigen::Matrix4d L = Eigen::LLT<Eigen::Matrix4d>(P * J * P).matrixL();
    const Eigen::Matrix4d U = P * L * P;
    const double e = U(3, 3);
    double* th = theta.data() + kTheta * i;
    th[0] = std::log(e);
    th[1] = std::log(U(0, 0) / e), th[2] = std::log(U(1, 1) / e), th[3] = std::log(U(2, 2) / e);
    th[4] = U(0, 1) / e, th[5] = U(0, 2) / e, th[6] = U(1, 2) / e;
    th[7] = U(0, 3) / e, th[8] = U(1, 3) / e, th[9] = U(2, 3) / e;
    // Friction and armature are squares: start them off zero, where the square's derivative would pin them there.
    for (int k = 10; k < 13; ++k) th[k] = std::sqrt(std::max(pi[kParametersPerLink * i + k], 1e-3));
  }
  return theta;
}

template <typename T>
std::vector<T> parameters_of(const T* theta, int n) {
  std::vector<T> pi(kParametersPerLink * n);
  for (int i = 0; i < n; ++i) link_parameters(theta + kTheta * i, pi.data() + kParametersPerLink * i);
  return pi;
}

// |A pi(theta) - c|^2 + prior^2 |pi(theta) - pi_nominal|^2.
struct ConsistentFit {
  const Eigen::MatrixXd* A;
  const Eigen::VectorXd* c;
  const Eigen::VectorXd* nominal;
  double prior;
  int n;
  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    const std::vector<T> pi = parameters_of(parameters[0], n);
    const int p = static_cast<int>(pi.size());
    for (int r = 0; r < A->rows(); ++r) {
      T sum = T(-(*c)[r]);
      for (int k = 0; k < p; ++k) sum += (*A)(r, k) * pi[k];
      residuals[r] = sum;
    }
    for (int k = 0; k < p; ++k) residuals[A->rows() + k] = prior * (pi[k] - (*nominal)[k]);
    return true;
  }
};

Eigen::VectorXd fit_consistent(const Eigen::MatrixXd& A, const Eigen::VectorXd& c, const Eigen::VectorXd& nominal,
                               double prior, int n, const IdentificationOptions& o,
                               ceres::Solver::Summary& summary) {
  Eigen::VectorXd theta = theta_of(nominal, n);
  auto* cost = new ceres::DynamicAutoDiffCostFunction<ConsistentFit, 13>(new ConsistentFit{&A, &c, &nominal, prior, n});
  cost->AddParameterBlock(static_cast<int>(theta.size()));
  cost->SetNumResiduals(static_cast<int>(A.rows() + nominal.size()));
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, theta.data());
  // The log-Cholesky exponents stay where exp is finite: a trust-region step into overflow would only be rejected.
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      problem.SetParameterLowerBound(theta.data(), kTheta * i + k, -30.0);
      problem.SetParameterUpperBound(theta.data(), kTheta * i + k, 30.0);
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = o.max_iterations;
  options.max_solver_time_in_seconds = o.max_wall_time;
  options.logging_type = ceres::SILENT;
  // The weak prior leaves a slow tail along poorly identified directions; stop when the cost settles.
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  ceres::Solve(options, &problem, &summary);
  const std::vector<double> pi = parameters_of(theta.data(), n);
  return Eigen::Map<const Eigen::VectorXd>(pi.data(), static_cast<int>(pi.size()));
}

// Where the robust first pass starts: the nominal robot's base parameters, no offsets.
Eigen::VectorXd start_point(const BaseParameters& base, const Robot& nominal, int fitted) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(fitted);
  x.head(base.size()) = base.of(parameter_vector(nominal));
  return x;
}

Termination termination_of(const ceres::Solver::Summary& s) {
  if (s.termination_type == ceres::CONVERGENCE || s.termination_type == ceres::USER_SUCCESS) return Termination::kSuccess;
  if (s.termination_type == ceres::NO_CONVERGENCE) return Termination::kNoConvergence;
  return Termination::kFailure;
}

}  // namespace

void IdentificationOptions::validate() const {
  if (!(loss_scale > 0.0)) throw InvalidInput("identify loss_scale " + std::to_string(loss_scale) + " must be positive");
  if (!(prior_weight >= 0.0)) throw InvalidInput("identify prior_weight must be zero or positive");
  if (max_iterations < 1) throw InvalidInput("identify max_iterations must be at least 1");
  if (!(max_wall_time > 0.0)) throw InvalidInput("identify max_wall_time must be positive");
}

bool physically_consistent(const Eigen::VectorXd& pi, int n) {
  for (int i = 0; i < n; ++i) {
    const Eigen::Matrix4d J = pseudo_inertia(pi, i);
    const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(J).eigenvalues().minCoeff();
    if (!(lowest > -1e-12 * std::max(1.0, J.trace()))) return false;
    for (int k = 10; k < 13; ++k) {
      if (pi[kParametersPerLink * i + k] < 0.0) return false;
    }
  }
  return true;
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
  // The stacked regressor, row s * n + j for joint j at sample s.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Y(samples * n, p);
  Eigen::VectorXd tau(samples * n);
  for (int s = 0; s < samples; ++s) {
    Y.middleRows(s * n, n) = regressor(nominal, data.q.row(s).transpose(), data.qd.row(s).transpose(), data.qdd.row(s).transpose());
    tau.segment(s * n, n) = data.tau.row(s).transpose();
  }
  // The fitted columns: the base regressor, then one unit column per joint for the torque offsets.
  const int fitted = r + (o.torque_offset ? n : 0);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> YB =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>::Zero(samples * n, fitted);
  for (int k = 0; k < r; ++k) YB.col(k) = Y.col(base.independent[k]);
  for (int j = 0; o.torque_offset && j < n; ++j) {
    for (int s = 0; s < samples; ++s) YB(s * n + j, r + j) = 1.0;
  }

  // Pass 1: unweighted, for the noise of each joint; pass 2: weighted by 1 / sigma_j.
  const bool robust = o.loss != IdentificationOptions::Loss::kNone;
  // Pass 1 without a robust loss is plain linear least squares: solved directly, by QR.
  const Eigen::VectorXd first_beta =
      robust ? base_least_squares(YB, tau, Eigen::VectorXd::Ones(n), n, o, start_point(base, nominal, fitted), true).beta
             : Eigen::VectorXd(YB.colPivHouseholderQr().solve(tau));
  const Eigen::VectorXd residual = tau - YB * first_beta;
  Eigen::VectorXd sigma(n);
  for (int j = 0; j < n; ++j) {
    std::vector<double> e;
    for (int s = 0; s < samples; ++s) e.push_back(residual[s * n + j]);
    if (robust) {  // 1.4826 x median absolute deviation: the noise level that outliers do not inflate
      for (double& x : e) x = std::abs(x);
      std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
      sigma[j] = 1.4826 * e[e.size() / 2];
    } else {
      double sum = 0.0;
      for (double x : e) sum += x * x;
      sigma[j] = std::sqrt(sum / std::max(1, samples - r / n));
    }
    // Exact data (simulated, noise-free) leaves only rounding: keep the weights finite and the joints comparable.
    sigma[j] = std::max(sigma[j], 1e-9 * std::max(1.0, data.tau.col(j).cwiseAbs().maxCoeff()));
  }
  const LeastSquares second = base_least_squares(YB, tau, sigma.cwiseInverse(), n, o, first_beta, robust);
  result.beta = second.beta.head(r);
  result.offset = o.torque_offset ? Eigen::VectorXd(second.beta.tail(n)) : Eigen::VectorXd::Zero(n);
  IdentificationSummary& summary = result.summary;
  summary.noise_sigma = sigma;
  summary.iterations = static_cast<int>(second.summary.iterations.size());
  summary.termination = termination_of(second.summary);
  summary.message = "Ceres " + second.summary.BriefReport();

  // The covariance (J^T J)^-1 of the weighted problem at the solution, each torque weighted by the robust loss's
  // derivative there; computed on the r x r normal matrix (Ceres's dense covariance would decompose the whole
  // Jacobian). A direction this log does not excite has no finite variance: its standard deviation is infinite.
  const Eigen::VectorXd final_residual = tau - YB * second.beta;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(fitted, fitted), Gw = Eigen::MatrixXd::Zero(fitted, fitted);
  for (int row = 0; row < YB.rows(); ++row) {
    const double s_j = sigma[row % n];
    const Eigen::VectorXd y = YB.row(row).transpose() / s_j;
    G.selfadjointView<Eigen::Lower>().rankUpdate(y);
    Gw.selfadjointView<Eigen::Lower>().rankUpdate(y, loss_weight(o, final_residual[row] / s_j));
  }
  G = G.selfadjointView<Eigen::Lower>();
  Gw = Gw.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(Gw);
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(G).eigenvalues();
  summary.condition_number = std::sqrt(eig.maxCoeff() / std::max(eig.minCoeff(), 1e-300));
  if (eigen.eigenvalues().minCoeff() > 1e-12 * eigen.eigenvalues().maxCoeff()) {
    const Eigen::MatrixXd V = eigen.eigenvectors();
    const Eigen::MatrixXd covariance = V * eigen.eigenvalues().cwiseInverse().asDiagonal() * V.transpose();
    const Eigen::VectorXd std = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    result.beta_std = std.head(r);
    result.offset_std = o.torque_offset ? Eigen::VectorXd(std.tail(n)) : Eigen::VectorXd::Zero(n);
  } else {
    result.beta_std = Eigen::VectorXd::Constant(r, INFINITY);
    result.offset_std = Eigen::VectorXd::Constant(n, o.torque_offset ? INFINITY : 0.0);
    summary.message += "; the log does not excite every base parameter (condition number " +
                       std::to_string(summary.condition_number) + "): standard deviations are infinite";
  }

  // A physically consistent full set: fitted to the torques, or to the base estimate.
  const Eigen::VectorXd pi_nominal = parameter_vector(nominal);
  Eigen::MatrixXd A;
  Eigen::VectorXd c;
  if (o.physically_consistent) {
    // |W (tau - Y pi)|^2 = |L^T pi - L^-1 b|^2 + const with Y^T W^2 Y = L L^T, b = Y^T W^2 tau: 13n residuals
    // instead of one per torque sample.
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(p, p);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(p);
    for (int row = 0; row < Y.rows(); ++row) {
      const double w = 1.0 / sigma[row % n];
      const Eigen::VectorXd y = Y.row(row).transpose() * w;
      H.selfadjointView<Eigen::Lower>().rankUpdate(y);
      b += y * (w * (tau[row] - result.offset[row % n]));
    }
    H = H.selfadjointView<Eigen::Lower>();
    H.diagonal().array() += 1e-12 * H.trace() / p;  // unidentifiable directions are left to the prior
    const Eigen::LLT<Eigen::MatrixXd> llt(H);
    A = llt.matrixU();
    c = llt.matrixL().solve(b);
  } else {
    // Base parameters matched, each in units of its standard deviation.
    A = Eigen::MatrixXd::Zero(r, p);
    for (int k = 0; k < r; ++k) {
      const double scale = 1.0 / std::max(result.beta_std[k], 1e-9 * std::max(1.0, std::abs(result.beta[k])));
      A(k, base.independent[k]) = scale;
      for (std::size_t d = 0; d < base.dependent.size(); ++d) A(k, base.dependent[d]) = scale * base.K(k, static_cast<int>(d));
    }
    c.resize(r);
    for (int k = 0; k < r; ++k) {
      const double scale = 1.0 / std::max(result.beta_std[k], 1e-9 * std::max(1.0, std::abs(result.beta[k])));
      c[k] = scale * result.beta[k];
    }
  }
  const double prior = std::sqrt(o.prior_weight) * std::sqrt(A.squaredNorm() / p);
  ceres::Solver::Summary consistent;
  result.pi = fit_consistent(A, c, pi_nominal, prior, n, o, consistent);
  result.identified = with_parameters(nominal, result.pi);
  summary.iterations += static_cast<int>(consistent.iterations.size());
  if (o.physically_consistent) {
    result.beta = base.of(result.pi);
    summary.termination = termination_of(consistent);
    summary.message = "Ceres " + consistent.BriefReport();
  } else if (termination_of(consistent) != Termination::kSuccess) {
    summary.message += "; consistent set: Ceres " + consistent.BriefReport();
  }
  Eigen::VectorXd fitted_beta(fitted);
  fitted_beta.head(r) = result.beta;
  if (o.torque_offset) fitted_beta.tail(n) = result.offset;
  const Eigen::VectorXd fit_residual = tau - YB * fitted_beta;
  summary.residual_rms = Eigen::VectorXd::Zero(n);
  for (int row = 0; row < fit_residual.size(); ++row) summary.residual_rms[row % n] += fit_residual[row] * fit_residual[row];
  summary.residual_rms = (summary.residual_rms / samples).cwiseSqrt();
  summary.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace trajan
