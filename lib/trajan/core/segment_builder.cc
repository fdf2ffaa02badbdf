#include "trajan/core/segment_builder.h"

#include <algorithm>

#include "trajan/core/error.h"

namespace trajan {

void SegmentBuilder::add(double duration, std::initializer_list<double> coefficients) {
  // Also dropped: a segment shorter than the rounding of the time it ends at (1e-13 s at 6924 s), which would leave
  // two equal breaks.
  const double end = breaks_.back() + duration;
  if (!keeps(duration) || !(end > breaks_.back())) return;
  if (coefficients.size() > kOrder) throw InvalidInput("SegmentBuilder takes polynomials of degree 5 at most");
  breaks_.push_back(end);
  std::vector<double> padded(kOrder, 0.0);
  std::copy(coefficients.begin(), coefficients.end(), padded.begin());
  coefficients_.insert(coefficients_.end(), padded.begin(), padded.end());
}

PiecewisePolynomial SegmentBuilder::build() const {
  if (empty()) throw InvalidInput("a profile with no segment of positive duration");
  // Store only the degree actually used, so that cubic profiles stay cubic.
  int degree = 0;
  for (std::size_t n = 0; n < coefficients_.size(); ++n) {
    if (coefficients_[n] != 0.0) degree = std::max(degree, static_cast<int>(n % kOrder));
  }
  std::vector<double> trimmed;
  const std::size_t segments = breaks_.size() - 1;
  for (std::size_t k = 0; k < segments; ++k) {
    trimmed.insert(trimmed.end(), coefficients_.begin() + k * kOrder, coefficients_.begin() + k * kOrder + degree + 1);
  }
  return PiecewisePolynomial(breaks_, 1, degree, std::move(trimmed));
}

}  // namespace trajan
