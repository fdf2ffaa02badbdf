#include "trajan/path/timed_path.h"

#include <algorithm>

#include "trajan/core/polynomial.h"

namespace trajan {

PiecewisePolynomial compose_timing(const PiecewisePolynomial& path, const PiecewisePolynomial& timing) {
  const int n = path.num_joints();
  std::vector<double> breaks{timing.start_time()}, coefficients;
  for (int k = 0; k < timing.num_segments(); ++k) {
    const std::span<const double> s = timing.coefficients(k, 0);
    const double length = timing.breaks()[k + 1] - timing.breaks()[k];
    const double from = s[0], to = polynomial::evaluate(s, length);
    // The times within the segment where s(t) crosses a break of the path.
    std::vector<double> cuts{0.0};
    const std::vector<double>& path_breaks = path.breaks();
    for (auto b = std::upper_bound(path_breaks.begin(), path_breaks.end() - 1, from);
         b < path_breaks.end() - 1 && *b < to; ++b) {
      const double at = *b;
      std::vector<double> offset(s.begin(), s.end());
      offset[0] -= at;
      const std::vector<double> roots = polynomial::real_roots(offset, 0.0, length);
      if (!roots.empty() && roots.front() - cuts.back() > 1e-12 * length && length - roots.front() > 1e-12 * length) {
        cuts.push_back(roots.front());
      }
    }
    cuts.push_back(length);
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      std::vector<double> sigma = polynomial::shifted(s, cuts[c]);  // s(t) from this piece's start
      const int segment = path.segment_index(polynomial::evaluate(s, 0.5 * (cuts[c] + cuts[c + 1])));
      sigma[0] -= path.breaks()[segment];  // in the path segment's own variable
      for (int j = 0; j < n; ++j) {
        const std::vector<double> q = polynomial::composed(path.coefficients(segment, j), sigma);
        coefficients.insert(coefficients.end(), q.begin(), q.end());
      }
      breaks.push_back(timing.breaks()[k] + cuts[c + 1]);
    }
  }
  return PiecewisePolynomial(std::move(breaks), n, path.degree() * timing.degree(), std::move(coefficients));
}

}  // namespace trajan
