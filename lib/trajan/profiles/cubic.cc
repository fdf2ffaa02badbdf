#include "trajan/profiles/cubic.h"

#include "trajan/profiles/hermite_spline.h"

namespace trajan {

std::array<double, 4> cubic_coefficients(double q0, double h, double v0, double v1, double T) {
  return {q0, v0, (3.0 * h - (2.0 * v0 + v1) * T) / (T * T), (-2.0 * h + (v0 + v1) * T) / (T * T * T)};
}

PiecewisePolynomial cubic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& v0,
                          const Eigen::VectorXd& v1, double duration) {
  return hermite_segments(1, {0.0, duration}, {q0, q1}, {v0, v1});
}

}  // namespace trajan
