#include "trajan/identify/consistent_parameters.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <optional>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/identify/ceres_termination.h"

namespace trajan {
namespace {

using detail::termination_of;

constexpr int kTheta = kParametersPerLink;  // 10 log-Cholesky entries + fv, fc, Ia (bounded below by 0) per link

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
                               Eigen::VectorXd theta, double prior, int n, const ConsistentFitOptions& o,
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
  Eigen::VectorXd pi(kParametersPerLink * n);
  for (int i = 0; i < n; ++i) link_parameters(theta.data() + kTheta * i, pi.data() + kParametersPerLink * i);
  return pi;
}

// From a consistent set theta near the estimate, Gauss-Newton steps of least norm in the log-Cholesky coordinates
// onto A pi(theta) = c: every iterate is consistent by construction, and where the estimate is realisable nearby
// they converge quadratically to a set that matches it exactly. Returns theta when they do (A pi = c to 1e-12).
std::optional<Eigen::VectorXd> match_exactly(const Eigen::MatrixXd& A, const Eigen::VectorXd& c,
                                             const Eigen::VectorXd& nominal, Eigen::VectorXd theta, int n,
                                             const ConsistentFitOptions& o) {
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

}  // namespace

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

ConsistentSet consistent_parameters(const Robot& nominal, const Eigen::MatrixXd& B_e, const Eigen::VectorXd& beta_e,
                                    const Eigen::MatrixXd& G_bb, const ConsistentFitOptions& o) {
  const int n = nominal.num_joints();
  const Eigen::VectorXd pi_nominal = parameter_vector(nominal);
  // Stage 1 in a metric that keeps the log-Cholesky fit well conditioned (each base parameter relative to its
  // size; the information matrix's condition, from units and correlations, stalls Levenberg-Marquardt), with the
  // nominal robot as a prior on what the log leaves open.
  const double typical = 1e-3 * std::max(beta_e.cwiseAbs().maxCoeff(), 1e-300);
  const Eigen::VectorXd relative = beta_e.cwiseAbs().cwiseMax(typical).cwiseInverse();
  const Eigen::MatrixXd A1 = relative.asDiagonal() * B_e;
  const Eigen::VectorXd c1 = relative.cwiseProduct(beta_e);
  ceres::Solver::Summary first_stage, consistent;
  ConsistentSet set;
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
  set.termination = Termination::kSuccess;
  set.message = "the consistent set matches the estimate exactly (its start: Ceres " +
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
    set.pi = exact_pi;
    set.iterations = static_cast<int>(first_stage.iterations.size());
  } else {
    // Levenberg-Marquardt creeps towards that boundary and stops where its steps fall below the tolerance, which
    // depends on the path: it starts from stage 1's set and from the nominal robot, and the nearer set is kept.
    const Eigen::MatrixXd U = Eigen::LLT<Eigen::MatrixXd>(G_bb).matrixU();
    const Eigen::MatrixXd UB = U * B_e;
    const Eigen::VectorXd Ub = U * beta_e;
    ceres::Solver::Summary from_nominal;
    const Eigen::VectorXd via_stage1 = fit_consistent(UB, Ub, pi_nominal, theta1, 0.0, n, o, consistent, 1e-6);
    const Eigen::VectorXd via_nominal =
        fit_consistent(UB, Ub, pi_nominal, theta_of(pi_nominal, n), 0.0, n, o, from_nominal, 1e-6);
    const bool nominal_nearer = from_nominal.final_cost < consistent.final_cost;
    set.pi = pi_of(nominal_nearer ? via_nominal : via_stage1, n);
    set.iterations = static_cast<int>(first_stage.iterations.size() + consistent.iterations.size() +
                                      from_nominal.iterations.size());
    if (nominal_nearer) std::swap(consistent, from_nominal);
    set.termination = termination_of(consistent);
    set.message = std::string("the nearest consistent set (from the ") +
                  (nominal_nearer ? "nominal robot" : "prior-weighted fit") + "): Ceres " + consistent.BriefReport() +
                  " (the prior-weighted fit: Ceres " + first_stage.BriefReport() + ")";
  }
  return set;
}

}  // namespace trajan
