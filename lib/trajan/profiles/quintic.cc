#include "trajan/profiles/quintic.h"

#include "trajan/profiles/hermite_spline.h"

namespace trajan {

std::array<double, 6> quintic_coefficients(double q0, double h, double v0, double v1, double a0, double a1,
                                           double T) {
  const double T2 = T * T, T3 = T2 * T;
  return {q0,
          v0,
          a0 / 2.0,
          (20.0 * h - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3),
          (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T3 * T),
          (12.0 * h - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T3 * T2)};
}

PiecewisePolynomial quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& v0,
                            const Eigen::VectorXd& v1, const Eigen::VectorXd& a0, const Eigen::VectorXd& a1,
                            double duration) {
  return hermite_segments(2, {0.0, duration}, {q0, q1}, {v0, v1}, {a0, a1});
}

}  // namespace trajan
