#include "trajan/profiles/quintic.h"

#include "trajan/profiles/hermite_spline.h"

namespace trajan {

PiecewisePolynomial quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, const Eigen::VectorXd& v0,
                            const Eigen::VectorXd& v1, const Eigen::VectorXd& a0, const Eigen::VectorXd& a1,
                            double duration) {
  return hermite_segments(2, {0.0, duration}, {q0, q1}, {v0, v1}, {a0, a1});
}

}  // namespace trajan
