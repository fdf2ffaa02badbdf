#pragma once

#include <initializer_list>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Builds a one-joint piecewise polynomial segment by segment, the way the analytic profiles are written: "for a
// duration d, q follows c0 + c1 tau + ...". Segments no longer than `min_duration` (phases that a case leaves empty,
// up to rounding), or too short to move the end time, are dropped.
class SegmentBuilder {
 public:
  explicit SegmentBuilder(double start_time, double min_duration = 1e-14)
      : breaks_{start_time}, min_duration_(min_duration) {}

  // Appends a segment of the given duration; coefficients ascending in local time, at most degree 5.
  void add(double duration, std::initializer_list<double> coefficients);
  // Appends a constant-jerk phase starting from state (q, v, a): q + v tau + a tau^2/2 + j tau^3/6.
  void add_constant_jerk(double duration, double q, double v, double a, double j) {
    add(duration, {q, v, a / 2.0, j / 6.0});
  }

  // Whether add() keeps a segment of this duration (longer than the minimum).
  bool keeps(double duration) const { return duration > min_duration_; }
  bool empty() const { return breaks_.size() < 2; }
  double end_time() const { return breaks_.back(); }
  PiecewisePolynomial build() const;

 private:
  static constexpr int kOrder = 6;
  std::vector<double> breaks_;
  std::vector<double> coefficients_;
  double min_duration_;
};

}  // namespace trajan
