#pragma once

// The notes' three multipoint cubic approaches (Biagiotti & Melchiorri §4.4). q: (knots x joints) positions at the
// given times.

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/hermite_spline.h"

namespace trajan {

// Approach 1: every knot's velocity given (velocities: knots x joints); acceleration jumps at via points.
PiecewisePolynomial cubic_spline_given_velocities(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                                  const Eigen::MatrixXd& velocities);

// Approach 2 (heuristic): via velocity 0 where the slopes d_k, d_{k+1} of the neighbouring chords differ in sign,
// (d_k + d_{k+1}) / 2 otherwise; start and end velocities given. Acceleration jumps at via points.
std::vector<Eigen::VectorXd> heuristic_via_velocities(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                                      const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_end);
PiecewisePolynomial cubic_spline_heuristic(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                           const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_end);

// Approach 3: continuous acceleration. Clamped ends take v_start and v_end; natural and periodic ignore them.
PiecewisePolynomial cubic_spline_continuous_acceleration(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                                         SplineEnds ends, const Eigen::VectorXd& v_start,
                                                         const Eigen::VectorXd& v_end);

}  // namespace trajan
