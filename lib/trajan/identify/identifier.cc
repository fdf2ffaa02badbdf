#include "trajan/identify/identifier.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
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
  for (int k = 10; k < 13; ++k) pi[k] = th[k];  // friction and armature, bounded below by zero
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
    for (int k = 10; k < 13; ++k) th[k] = std::max(pi[kParametersPerLink * i + k], 0.0);
  }
  return theta;
}

template <typename T>
std::vector<T> parameters_of(const T* theta, int n) {
  std::vector<T> pi(kParametersPerLink * n);
  for (int i = 0; i < n; ++i) link_parameters(theta + kTheta * i, pi.data() + kParametersPerLink * i);
  return pi;
}

constexpr double kMaxExponent = 30.0;  // of the log-Cholesky exponents: e^60 in a pseudo-inertia is no real link

// |A pi(theta) - c|^2 + prior^2 (|pi(theta) - pi_nominal|^2 + |chol(theta) - chol(theta_nominal)|^2): the prior
// both on the parameters and on the log-Cholesky coordinates, which keeps the directions the data leaves open at
// moderate exponents (left free, they drift towards exp's overflow, and the trust region stalls there).
// pi(theta) is link by link, so its Jacobian is block diagonal: each link's 13 x 13 block by forward-mode
// differentiation (ceres::Jet), then J = [A; prior] times the blocks, instead of differentiating A pi(theta) as a whole.
class ConsistentFit : public ceres::CostFunction {
 public:
  ConsistentFit(const Eigen::MatrixXd& A, const Eigen::VectorXd& c, const Eigen::VectorXd& nominal,
                const Eigen::VectorXd& theta_nominal, double prior, int n)
      : A_(A), c_(c), nominal_(nominal), theta_nominal_(theta_nominal), prior_(prior), n_(n) {
    mutable_parameter_block_sizes()->push_back(kTheta * n);
    set_num_residuals(static_cast<int>(A.rows()) + kParametersPerLink * n + 10 * n);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* theta = parameters[0];
    // A trust-region step that would overflow exp is a failed evaluation: Ceres rejects it and shrinks the region.
    // (Bounds on the exponents instead make Ceres project its steps, and its linear model then stalls.)
    for (int i = 0; i < n_; ++i) {
      for (int k = 0; k < 4; ++k) {
        if (!(theta[kTheta * i + k] < kMaxExponent)) return false;
      }
    }
    using Jet = ceres::Jet<double, kTheta>;
    const int p = kParametersPerLink * n_, e = static_cast<int>(A_.rows());
    Eigen::VectorXd pi(p);
    std::vector<Eigen::Matrix<double, kParametersPerLink, kTheta>> blocks(n_);
    for (int i = 0; i < n_; ++i) {
      Jet th[kTheta], out[kParametersPerLink];
      for (int k = 0; k < kTheta; ++k) th[k] = Jet(theta[kTheta * i + k], k);
      link_parameters(th, out);
      for (int k = 0; k < kParametersPerLink; ++k) {
        pi[kParametersPerLink * i + k] = out[k].a;
        blocks[i].row(k) = out[k].v.transpose();
      }
    }
    Eigen::Map<Eigen::VectorXd> r(residuals, num_residuals());
    r.head(e) = A_ * pi - c_;
    r.segment(e, p) = prior_ * (pi - nominal_);
    for (int i = 0; i < n_; ++i) {
      for (int k = 0; k < 10; ++k) r[e + p + 10 * i + k] = prior_ * (theta[kTheta * i + k] - theta_nominal_[kTheta * i + k]);
    }
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(jacobians[0], num_residuals(), kTheta * n_);
      J.setZero();
      for (int i = 0; i < n_; ++i) {
        J.block(0, kTheta * i, e, kTheta) = A_.middleCols(kParametersPerLink * i, kParametersPerLink) * blocks[i];
        J.block(e + kParametersPerLink * i, kTheta * i, kParametersPerLink, kTheta) = prior_ * blocks[i];
        J.block(e + p + 10 * i, kTheta * i, 10, 10).diagonal().setConstant(prior_);
      }
    }
    return true;
  }

 private:
  const Eigen::MatrixXd& A_;
  const Eigen::VectorXd& c_;
  const Eigen::VectorXd& nominal_;
  const Eigen::VectorXd& theta_nominal_;
  double prior_;
  int n_;
};

// Levenberg-Marquardt from theta (log-Cholesky coordinates); returns the final coordinates.
Eigen::VectorXd fit_consistent(const Eigen::MatrixXd& A, const Eigen::VectorXd& c, const Eigen::VectorXd& nominal,
                               Eigen::VectorXd theta, double prior, int n, const IdentificationOptions& o,
                               ceres::Solver::Summary& summary, double function_tolerance) {
  // Armatures not estimated stay the nominal robot's.
  std::vector<int> constant;
  for (int i = 0; !o.estimate_armature && i < n; ++i) {
    constant.push_back(kTheta * i + 12);
    theta[kTheta * i + 12] = nominal[kParametersPerLink * i + 12];
  }
  const Eigen::VectorXd theta_nominal = theta_of(nominal, n);
  auto* cost = new ConsistentFit(A, c, nominal, theta_nominal, prior, n);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, theta.data());
  for (int i = 0; i < n; ++i) {
    // Friction and armature as bounds, not squares: a square's derivative vanishes at zero, where an estimate that
    // the data would make negative ends up, and Levenberg-Marquardt stalls there.
    for (int k = 10; k < 13; ++k) problem.SetParameterLowerBound(theta.data(), kTheta * i + k, 0.0);
  }
  if (!constant.empty()) problem.SetManifold(theta.data(), new ceres::SubsetManifold(static_cast<int>(theta.size()), constant));
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = o.max_iterations;
  options.max_solver_time_in_seconds = o.max_wall_time;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = function_tolerance;
  options.gradient_tolerance = 1e-12;
  options.parameter_tolerance = 1e-10;
  ceres::Solve(options, &problem, &summary);
  return theta;
}

Eigen::VectorXd pi_of(const Eigen::VectorXd& theta, int n) {
  const std::vector<double> pi = parameters_of(theta.data(), n);
  return Eigen::Map<const Eigen::VectorXd>(pi.data(), static_cast<int>(pi.size()));
}

// From a consistent set theta near the estimate, Gauss-Newton steps of least norm in the log-Cholesky coordinates
// onto A pi(theta) = c: every iterate is consistent by construction, and where the estimate is realisable nearby
// they converge quadratically to a set that matches it exactly. Returns theta when they do (A pi = c to 1e-12).
std::optional<Eigen::VectorXd> match_exactly(const Eigen::MatrixXd& A, const Eigen::VectorXd& c,
                                             const Eigen::VectorXd& nominal, Eigen::VectorXd theta, int n,
                                             const IdentificationOptions& o) {
  const Eigen::VectorXd theta_nominal = theta_of(nominal, n);
  const ConsistentFit cost(A, c, nominal, theta_nominal, 0.0, n);
  const int rows = cost.num_residuals();
  Eigen::VectorXd residual(rows);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J(rows, theta.size());
  const auto misfit = [&](const Eigen::VectorXd& x, double** jacobian) {
    const double* parameters[] = {x.data()};
    return cost.Evaluate(parameters, residual.data(), jacobian) ? residual.head(A.rows()).norm() : INFINITY;
  };
  double* jacobians[] = {J.data()};
  double current = misfit(theta, jacobians);
  for (int iteration = 0; iteration < 20 && std::isfinite(current); ++iteration) {
    if (current <= 1e-12 * c.norm()) return theta;
    Eigen::MatrixXd Jr = J.topRows(A.rows());
    for (int i = 0; !o.estimate_armature && i < n; ++i) Jr.col(kTheta * i + 12).setZero();  // kept at the nominal
    const Eigen::VectorXd step = Jr.completeOrthogonalDecomposition().solve(residual.head(A.rows()));
    // The full step, or the first of its halves that lowers the misfit (the map is not linear far away).
    double length = 1.0, next = misfit(theta - step, nullptr);
    while (!(next < current) && length > 1e-9) {
      length *= 0.5;
      next = misfit(theta - length * step, nullptr);
    }
    if (!(next < current)) return std::nullopt;
    theta -= length * step;
    current = misfit(theta, jacobians);
  }
  return current <= 1e-12 * c.norm() ? std::optional<Eigen::VectorXd>(theta) : std::nullopt;
}

// Every link with a first moment has a mass (a robot file stores the centre of mass h / m).
bool consistent_masses(const Eigen::VectorXd& pi, int n) {
  for (int i = 0; i < n; ++i) {
    const double m = pi[kParametersPerLink * i];
    if (!(m > 0.0) && pi.segment<3>(kParametersPerLink * i + 1).norm() > 0.0) return false;
  }
  return true;
}

// The prior's weight: prior_weight times the least-determined direction the data fixes (the smallest singular value
// of A), so that the nominal robot decides only what the log leaves open and never pulls an estimated direction.
double prior_scale(const Eigen::MatrixXd& A, double prior_weight) {
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
  return std::sqrt(prior_weight) * (s.size() ? s.minCoeff() : 0.0);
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
  // Stage 1 in a metric that keeps the log-Cholesky fit well conditioned (each base parameter relative to its
  // size; the information matrix's condition, from units and correlations, stalls Levenberg-Marquardt), with the
  // nominal robot as a prior on what the log leaves open.
  const double typical = 1e-3 * std::max(beta_e.cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::VectorXd relative = beta_e.cwiseAbs().cwiseMax(typical).cwiseInverse();
  const Eigen::MatrixXd A1 = relative.asDiagonal() * B_e;
  const Eigen::VectorXd c1 = relative.cwiseProduct(beta_e);
  ceres::Solver::Summary first_stage, consistent;
  const Eigen::VectorXd theta1 = fit_consistent(A1, c1, pi_nominal, theta_of(pi_nominal, n),
                                                prior_scale(A1, o.prior_weight), n, o, first_stage, 1e-8);
  // Stage 2: where the estimate is physically realisable near that set, Gauss-Newton steps within the consistent
  // sets match it exactly, and the file reproduces the estimate. Otherwise the nearest consistent set in the
  // information metric, |U (B pi - beta)|^2, U^T U the information of the excited base parameters (offsets held at
  // the estimate), from stage 1's set and without the prior (which stage 1 has spent on the directions the log
  // leaves open). Its optimum lies on the boundary of the consistent set, which the log-Cholesky form only
  // approaches: it stops when the cost settles to 1e-6. A robot file stores each link's mass, centre of mass and
  // inertia about it, so the set must also survive that round trip (a near-zero mass with a first moment would not).
  const auto representable = [&](const Eigen::VectorXd& pi) {
    const Eigen::VectorXd back = parameter_vector(with_parameters(nominal, pi));
    return physically_consistent(back, n) && consistent_masses(back, n) &&
           (B_e * back - beta_e).norm() <= 1e-10 * beta_e.norm();
  };
  const std::optional<Eigen::VectorXd> exact = match_exactly(A1, c1, pi_nominal, theta1, n, o);
  Termination consistent_termination = Termination::kSuccess;
  std::string consistent_message = "the consistent set matches the estimate exactly (its start: Ceres " +
                                   first_stage.BriefReport() + ")";
  // Friction and armature that the estimate puts at zero come out of the steps as round-off either side of it.
  Eigen::VectorXd exact_pi = exact ? pi_of(*exact, n) : Eigen::VectorXd();
  for (int i = 0; exact && i < n; ++i) {
    for (int k = 10; k < 13; ++k) {
      double& x = exact_pi[kParametersPerLink * i + k];
      if (x < 0.0 && x > -1e-9) x = 0.0;
    }
  }
  if (exact && representable(exact_pi)) {
    result.pi = exact_pi;
    summary.iterations += static_cast<int>(first_stage.iterations.size());
  } else {
    const Eigen::MatrixXd U = Eigen::LLT<Eigen::MatrixXd>(G_bb).matrixU();
    result.pi = pi_of(fit_consistent(U * B_e, U * beta_e, pi_nominal, theta1, 0.0, n, o, consistent, 1e-6), n);
    summary.iterations += static_cast<int>(first_stage.iterations.size() + consistent.iterations.size());
    consistent_termination = termination_of(consistent);
    consistent_message = "the nearest consistent set: Ceres " + consistent.BriefReport();
  }
  result.identified = with_parameters(nominal, result.pi);
  result.pi = parameter_vector(result.identified);  // what the file holds, to the last bit
  for (int j = 0; j < n; ++j) result.identified.links[j].torque_offset = result.offset[j];
  if (o.physically_consistent) {
    result.beta = base.of(result.pi);
    summary.termination = consistent_termination;
    summary.message = consistent_message;
  } else if (consistent_termination != Termination::kSuccess) {
    summary.message += "; " + consistent_message;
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
