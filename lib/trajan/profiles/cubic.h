#pragma once

#include <Eigen/Core>
#include <array>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// The cubic a0 + a1 tau + a2 tau^2 + a3 tau^3 on [0, T] with q(0) = q0, q(T) = q0 + h, qd(0) = v0, qd(T) = v1
// (the notes' cubic; erratum 2 for the multipoint form): a2 = (3h - (2 v0 + v1) T) / T^2,
// a3 = (-2h + (v0 + v1) T) / T^3.
std::array<double, 4> cubic_coefficients(double q0, double h, double v0, double v1, double T);

// One cubic per joint over [0, duration].
PiecewisePolynomial cubic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& v0,
                          const Eigen::VectorXd& v1, double duration);

}  // namespace trajan
