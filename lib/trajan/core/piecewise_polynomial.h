#pragma once

// The one trajectory type of trajan (DESIGN.md): a vector-valued piecewise polynomial. Segment k covers
// [breaks[k], breaks[k+1]]; on it, joint i follows sum_p c(k, i, p) (t - breaks[k])^p. Every generator returns one,
// and the summary, the limit checks and the CSV writer read one.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace trajan {

// Samples of a trajectory: rows are sample times, columns joints; derivative[0] = position ... derivative[3] = jerk.
struct TrajectorySamples {
  Eigen::VectorXd t;                         // [s]
  std::array<Eigen::MatrixXd, 4> derivative;  // q [rad|m], qd [/s], qdd [/s^2], qddd [/s^3]
};

// The largest |d^order q_i / dt^order| of one joint over the whole trajectory, and where it is attained.
struct PeakValue {
  double value = 0.0;  // [unit / s^order]
  double time = 0.0;   // [s]
};

class PiecewisePolynomial {
 public:
  // breaks: strictly increasing, at least two. coefficients: segment-major, then joint, then ascending power, i.e.
  // coefficients[(k * num_joints + i) * order + p] with order = degree + 1. Throws InvalidInput on any mismatch.
  PiecewisePolynomial(std::vector<double> breaks, int num_joints, int degree, std::vector<double> coefficients);

  // A trajectory that holds `position` over [start, end].
  static PiecewisePolynomial constant(const Eigen::VectorXd& position, double start, double end);

  // Joint-wise stacking: joint i of the result is per_joint[i] (each with one joint). All must span the same
  // interval (within 1e-12 of its length); the result's breaks are the union of theirs.
  static PiecewisePolynomial stack(const std::vector<PiecewisePolynomial>& per_joint);

  int num_joints() const { return num_joints_; }
  int num_segments() const { return static_cast<int>(breaks_.size()) - 1; }
  int degree() const { return order_ - 1; }
  double start_time() const { return breaks_.front(); }
  double end_time() const { return breaks_.back(); }
  double duration() const { return end_time() - start_time(); }
  // How well the break times are known: 16 eps of the latest (they are sums of durations). A derivative at a break
  // is known only to the next derivative's size times this.
  double break_rounding() const {
    return 16.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(start_time()), std::abs(end_time()));
  }
  const std::vector<double>& breaks() const { return breaks_; }

  // Coefficients of joint i on segment k, ascending powers of (t - breaks[k]).
  std::span<const double> coefficients(int segment, int joint) const;

  // The segment that holds t: the last k with breaks[k] <= t, clamped to the first and last segment.
  int segment_index(double t) const;

  Eigen::VectorXd value(double t) const { return derivative(t, 0); }
  // d^order q / dt^order at t (0 <= order). Outside [start, end] the end segments are extrapolated.
  Eigen::VectorXd derivative(double t, int order) const;
  // The same on a given segment, so a caller can read the one-sided values at a break.
  Eigen::VectorXd derivative_on_segment(int segment, double t, int order) const;

  // Position to jerk at t0 + k / rate_hz for k = 0, 1, ..., and at the end time if the grid misses it.
  TrajectorySamples sample(double rate_hz) const;

  // Exact per-joint max of |d^order q / dt^order| over the whole trajectory: the segment ends (both one-sided values
  // at every break) and the real roots of the next derivative inside each segment.
  std::vector<PeakValue> peak_abs(int order) const;

  // Per joint, the largest jump of d^order q / dt^order across an interior break (0 where it is continuous).
  std::vector<double> max_jump(int order) const;

  // Per joint, the integral over the whole trajectory of (d^order q / dt^order)^2, exact (e.g. order 3: the
  // squared-jerk cost of minimum-jerk planning).
  std::vector<double> integral_of_squared(int order) const;

  // The trajectory run `factor` times slower about its start: q'(t) = q(t0 + (t - t0) / factor), so velocities
  // scale by 1/factor, accelerations by 1/factor^2, jerks by 1/factor^3. factor > 0.
  PiecewisePolynomial time_scaled(double factor) const;

  // The same trajectory starting at `start` instead of start_time().
  PiecewisePolynomial shifted_to(double start) const;

  // This trajectory followed by `next`, whose start is moved to this one's end. Joint counts must agree.
  PiecewisePolynomial followed_by(const PiecewisePolynomial& next) const;

 private:
  std::vector<double> breaks_;
  int num_joints_;
  int order_;  // coefficients per polynomial (degree + 1)
  std::vector<double> coefficients_;
};

}  // namespace trajan
