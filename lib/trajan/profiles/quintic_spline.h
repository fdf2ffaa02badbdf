#pragma once

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/hermite_spline.h"

namespace trajan {

// Multipoint quintic with continuous acceleration: the quintic spline continuous up to the fourth derivative (so
// jerk is continuous too), through q (knots x joints) at the given times. Clamped ends take the start and end
// velocity and acceleration; natural ends set jerk and snap to zero there instead.
PiecewisePolynomial quintic_spline(const std::vector<double>& times, const Eigen::MatrixXd& q, SplineEnds ends,
                                   const Eigen::VectorXd& v_start, const Eigen::VectorXd& a_start,
                                   const Eigen::VectorXd& v_end, const Eigen::VectorXd& a_end);

}  // namespace trajan
