#include "trajan/identify/base_parameters.h"

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <sstream>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/regressor.h"

namespace trajan {
namespace {

// A column whose norm is below this fraction of the largest is zero in exact arithmetic: what is left is round-off
// (e.g. cos(pi/2) = 6e-17 in a DH rotation). Physical columns of different units differ by a few decades at most;
// round-off columns sit 15 decades down.
constexpr double kStructuralZero = 1e-10;
// The rank decision on unit-norm columns: a pivot below this fraction of the largest makes its column dependent.
// Exact dependencies leave pivots at round-off (1e-14 and below); independent columns of a real chain stay above
// 1e-6 over the random states (base_parameters_test prints the gap).
constexpr double kRankTolerance = 1e-9;
// Coefficients of K below this (relative to the columns' scales) are round-off of an exact zero.
constexpr double kCoefficientRoundOff = 1e-9;

// Y stacked over random states (q within the position limits, or [-pi, pi]; qd and qdd spread over a few units).
Eigen::MatrixXd stacked_regressor(const Robot& robot, int samples) {
  const int n = robot.num_joints(), p = kParametersPerLink * n;
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd W(samples * n, p);
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      const Link& l = robot.links[i];
      const double lo = std::isfinite(l.position_min) ? l.position_min : -M_PI;
      const double hi = std::isfinite(l.position_max) ? l.position_max : M_PI;
      q[i] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * u(rng);
      qd[i] = 2.0 * u(rng);
      qdd[i] = 5.0 * u(rng);
    }
    W.middleRows(s * n, n) = regressor(robot, q, qd, qdd);
  }
  return W;
}

}  // namespace

std::vector<std::string> parameter_names(int num_joints) {
  static const char* names[kParametersPerLink] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz",
                                                  "Iyy", "Iyz", "Izz", "fv", "fc", "Ia"};
  std::vector<std::string> out;
  for (int i = 1; i <= num_joints; ++i) {
    for (const char* n : names) out.push_back(std::string(n) + std::to_string(i));
  }
  return out;
}

Eigen::VectorXd BaseParameters::of(const Eigen::VectorXd& pi) const { return map() * pi; }

Eigen::MatrixXd BaseParameters::map() const {
  const int p = static_cast<int>(independent.size() + dependent.size());
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(size(), p);
  for (int k = 0; k < size(); ++k) {
    B(k, independent[k]) = 1.0;
    for (std::size_t d = 0; d < dependent.size(); ++d) B(k, dependent[d]) = K(k, static_cast<int>(d));
  }
  return B;
}

Eigen::MatrixXd BaseParameters::regressor(const Eigen::MatrixXd& Y) const {
  Eigen::MatrixXd YB(Y.rows(), size());
  for (int k = 0; k < size(); ++k) YB.col(k) = Y.col(independent[k]);
  return YB;
}

BaseParameters base_parameters(const Robot& robot, int samples) {
  const int n = robot.num_joints(), p = kParametersPerLink * n;
  if (samples <= 0) samples = 4 * p;
  const Eigen::MatrixXd W = stacked_regressor(robot, samples);
  // Columns scaled to unit norm so that the rank decision does not depend on the units of the parameters; columns
  // of round-off size are zero (scaling them up would make noise look independent, with 1e30 coefficients).
  const Eigen::VectorXd norms = W.colwise().norm().transpose();
  const double largest = norms.maxCoeff();
  Eigen::MatrixXd scaled = Eigen::MatrixXd::Zero(W.rows(), p);
  for (int c = 0; c < p; ++c) {
    if (norms[c] > kStructuralZero * largest) scaled.col(c) = W.col(c) / norms[c];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
  qr.setThreshold(kRankTolerance);
  const int r = static_cast<int>(qr.rank());
  const Eigen::VectorXi perm = qr.colsPermutation().indices();
  BaseParameters b;
  for (int k = 0; k < p; ++k) (k < r ? b.independent : b.dependent).push_back(perm[k]);
  const Eigen::MatrixXd R = qr.matrixR().topRows(r).template triangularView<Eigen::Upper>();
  b.smallest_pivot = r > 0 ? std::abs(R(r - 1, r - 1)) / std::abs(R(0, 0)) : 0.0;
  b.largest_dropped_pivot = r < p && r < W.rows() ? std::abs(qr.matrixR()(r, r)) / std::abs(R(0, 0)) : 0.0;
  // K in unscaled units: Y_D = Y_B K (scaled: Ks = R11^-1 R12); a zero column has a zero row of R12.
  const Eigen::MatrixXd Ks = R.leftCols(r).template triangularView<Eigen::Upper>().solve(R.rightCols(p - r));
  b.K = Eigen::MatrixXd::Zero(r, p - r);
  const std::vector<std::string> names = parameter_names(n);
  for (int i = 0; i < r; ++i) {
    std::ostringstream m;
    m << names[b.independent[i]];
    for (int j = 0; j < p - r; ++j) {
      if (std::abs(Ks(i, j)) < kCoefficientRoundOff || norms[b.dependent[j]] <= kStructuralZero * largest) continue;
      b.K(i, j) = Ks(i, j) * norms[b.dependent[j]] / norms[b.independent[i]];
      m << (b.K(i, j) < 0 ? " - " : " + ") << std::abs(b.K(i, j)) << "*" << names[b.dependent[j]];
    }
    b.names.push_back(m.str());
  }
  return b;
}

}  // namespace trajan
