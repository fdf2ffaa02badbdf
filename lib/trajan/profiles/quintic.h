#pragma once

#include <Eigen/Core>
#include <array>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// The quintic sum a_i tau^i on [0, T] meeting q, qd, qdd at both ends (the notes' quintic with erratum 1):
// a3 = [20h - (8 v1 + 12 v0) T - (3 a0 - a1) T^2] / (2 T^3)
// a4 = [-30h + (14 v1 + 16 v0) T + (3 a0 - 2 a1) T^2] / (2 T^4)
// a5 = [12h - 6 (v1 + v0) T + (a1 - a0) T^2] / (2 T^5)
std::array<double, 6> quintic_coefficients(double q0, double h, double v0, double v1, double a0, double a1,
                                           double T);

// One quintic per joint over [0, duration].
PiecewisePolynomial quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& v0,
                            const Eigen::VectorXd& v1, const Eigen::VectorXd& a0, const Eigen::VectorXd& a1,
                            double duration);

}  // namespace trajan
