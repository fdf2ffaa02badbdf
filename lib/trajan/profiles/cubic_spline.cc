#include "trajan/profiles/cubic_spline.h"

#include "trajan/core/error.h"

namespace trajan {
namespace {

std::vector<Eigen::VectorXd> rows_of(const Eigen::MatrixXd& m) {
  std::vector<Eigen::VectorXd> rows;
  for (int k = 0; k < m.rows(); ++k) rows.emplace_back(m.row(k).transpose());
  return rows;
}

}  // namespace

PiecewisePolynomial cubic_spline_given_velocities(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                                  const Eigen::MatrixXd& velocities) {
  if (velocities.rows() != q.rows() || velocities.cols() != q.cols()) {
    throw InvalidInput("approach 1 of the multipoint cubic needs a velocity for every joint at every knot");
  }
  return hermite_segments(1, times, rows_of(q), rows_of(velocities));
}

std::vector<Eigen::VectorXd> heuristic_via_velocities(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                                      const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_end) {
  const int knots = static_cast<int>(q.rows());
  std::vector<Eigen::VectorXd> v(knots, Eigen::VectorXd::Zero(q.cols()));
  v.front() = v_start;
  v.back() = v_end;
  for (int k = 1; k + 1 < knots; ++k) {
    for (int i = 0; i < q.cols(); ++i) {
      const double before = (q(k, i) - q(k - 1, i)) / (times[k] - times[k - 1]);
      const double after = (q(k + 1, i) - q(k, i)) / (times[k + 1] - times[k]);
      const bool same_sign = (before > 0.0 && after > 0.0) || (before < 0.0 && after < 0.0);
      v[k][i] = same_sign ? 0.5 * (before + after) : 0.0;
    }
  }
  return v;
}

PiecewisePolynomial cubic_spline_heuristic(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                           const Eigen::VectorXd& v_start, const Eigen::VectorXd& v_end) {
  return hermite_segments(1, times, rows_of(q), heuristic_via_velocities(times, q, v_start, v_end));
}

PiecewisePolynomial cubic_spline_continuous_acceleration(const std::vector<double>& times, const Eigen::MatrixXd& q,
                                                         SplineEnds ends, const Eigen::VectorXd& v_start,
                                                         const Eigen::VectorXd& v_end) {
  return smooth_hermite_spline(1, times, q, ends, {v_start}, {v_end});
}

}  // namespace trajan
