#include "trajan/profiles/quintic_spline.h"

namespace trajan {

PiecewisePolynomial quintic_spline(const std::vector<double>& times, const Eigen::MatrixXd& q, SplineEnds ends,
                                   const Eigen::VectorXd& v_start, const Eigen::VectorXd& a_start,
                                   const Eigen::VectorXd& v_end, const Eigen::VectorXd& a_end) {
  return smooth_hermite_spline(2, times, q, ends, {v_start, a_start}, {v_end, a_end});
}

}  // namespace trajan
