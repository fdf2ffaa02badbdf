#pragma once

// Log times for simulation tests: start, start + step, ... up to end (inclusive within rounding).

#include <vector>

namespace trajan::test {

inline std::vector<double> time_grid(double start, double end, double step) {
  std::vector<double> t;
  for (int k = 0; start + k * step <= end + 1e-12; ++k) t.push_back(start + k * step);
  return t;
}

}  // namespace trajan::test
