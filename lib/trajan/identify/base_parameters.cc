#include "trajan/identify/base_parameters.h"

#include <Eigen/QR>
#include <cmath>
#include <random>
#include <sstream>

#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/regressor.h"

namespace trajan {

std::vector<std::string> parameter_names(int num_joints) {
  static const char* names[kParametersPerLink] = {"m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz",
                                                  "Iyy", "Iyz", "Izz", "fv", "fc", "Ia"};
  std::vector<std::string> out;
  for (int i = 1; i <= num_joints; ++i) {
    for (const char* n : names) out.push_back(std::string(n) + std::to_string(i));
  }
  return out;
}

Eigen::VectorXd BaseParameters::of(const Eigen::VectorXd& pi) const {
  Eigen::VectorXd beta(size()), d(static_cast<int>(dependent.size()));
  for (int k = 0; k < size(); ++k) beta[k] = pi[independent[k]];
  for (std::size_t k = 0; k < dependent.size(); ++k) d[static_cast<int>(k)] = pi[dependent[k]];
  if (d.size() > 0) beta += K * d;
  return beta;
}

Eigen::MatrixXd BaseParameters::regressor(const Eigen::MatrixXd& Y) const {
  Eigen::MatrixXd YB(Y.rows(), size());
  for (int k = 0; k < size(); ++k) YB.col(k) = Y.col(independent[k]);
  return YB;
}

BaseParameters base_parameters(const Robot& robot, int samples) {
  const int n = robot.num_joints(), p = kParametersPerLink * n;
  if (samples <= 0) samples = 4 * p;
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
  // Columns scaled to unit norm so that the rank decision does not depend on the units of the parameters.
  const Eigen::VectorXd norms = W.colwise().norm().transpose();
  Eigen::MatrixXd scaled = W;
  for (int c = 0; c < p; ++c) {
    if (norms[c] > 0.0) scaled.col(c) /= norms[c];
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
  qr.setThreshold(1e-9);
  const int r = static_cast<int>(qr.rank());
  const Eigen::VectorXi perm = qr.colsPermutation().indices();
  BaseParameters b;
  for (int k = 0; k < p; ++k) (k < r ? b.independent : b.dependent).push_back(perm[k]);
  // K in unscaled units: Y_D = Y_B K.
  const Eigen::MatrixXd R = qr.matrixR().topRows(r).template triangularView<Eigen::Upper>();
  const Eigen::MatrixXd R11 = R.leftCols(r).template triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Ks = R11.template triangularView<Eigen::Upper>().solve(R.rightCols(p - r));
  b.K.resize(r, p - r);
  for (int i = 0; i < r; ++i) {
    for (int j = 0; j < p - r; ++j) b.K(i, j) = Ks(i, j) * norms[b.dependent[j]] / norms[b.independent[i]];
  }
  // Drop round-off from K and name each combination.
  const std::vector<std::string> names = parameter_names(n);
  for (int i = 0; i < r; ++i) {
    std::ostringstream m;
    m << names[b.independent[i]];
    for (int j = 0; j < p - r; ++j) {
      if (std::abs(b.K(i, j)) < 1e-9) {
        b.K(i, j) = 0.0;
        continue;
      }
      m << (b.K(i, j) < 0 ? " - " : " + ") << std::abs(b.K(i, j)) << "*" << names[b.dependent[j]];
    }
    b.names.push_back(m.str());
  }
  return b;
}

}  // namespace trajan
