#pragma once

#include <Eigen/Core>
#include <array>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// The quintic sum a_i tau^i on [0, T] meeting q, qd, qdd at both ends (the notes' quintic with erratum 1):
// a3 = [20h - (8 v1 + 12 v0) T - (3 a0 - a1) T^2] / (2 T^3)
// a4 = [-30h + (14 v1 + 16 v0) T + (3 a0 - 2 a1) T^2] / (2 T^4)
// a5 = [12h - 6 (v1 + v0) T + (a1 - a0) T^2] / (2 T^5)
// A template so that the optimiser differentiates the same formula (S = ceres::Jet or a second-order type).
template <typename S>
std::array<S, 6> quintic_coefficients(double q0, double h, const S& v0, const S& v1, const S& a0, const S& a1,
                                      const S& T) {
  const S T2 = T * T, T3 = T2 * T;
  return {S(q0),
          v0,
          a0 / 2.0,
          (20.0 * h - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3),
          (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T3 * T),
          (12.0 * h - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T3 * T2)};
}

// One quintic per joint over [0, duration].
PiecewisePolynomial quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& v0,
                            const Eigen::VectorXd& v1, const Eigen::VectorXd& a0, const Eigen::VectorXd& a1,
                            double duration);

}  // namespace trajan
