#include "trajan/core/polynomial.h"

#include <algorithm>
#include <cmath>

namespace trajan::polynomial {
namespace {

// i! / (i - order)!: the factor that differentiating x^i `order` times brings down.
double falling_factorial(int i, int order) {
  double f = 1.0;
  for (int k = 0; k < order; ++k) f *= i - k;
  return f;
}

// Index of the highest nonzero coefficient, or -1 for the zero polynomial.
int degree_of(std::span<const double> c) {
  for (int i = static_cast<int>(c.size()) - 1; i >= 0; --i) {
    if (c[i] != 0.0) return i;
  }
  return -1;
}

// The unique root of a monotone p in [a, b] with p(a), p(b) of opposite signs, by bisection to the last bit.
double bisect(std::span<const double> c, double a, double b, double pa) {
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;  // no double left between a and b
    const double pm = evaluate(c, m);
    if (pm == 0.0) return m;
    if ((pm < 0.0) == (pa < 0.0)) {
      a = m;
      pa = pm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

double evaluate(std::span<const double> c, double x, int order) {
  double acc = 0.0;
  for (int i = static_cast<int>(c.size()) - 1; i >= order; --i) acc = acc * x + c[i] * falling_factorial(i, order);
  return acc;
}

std::vector<double> derivative(std::span<const double> c, int order) {
  std::vector<double> d;
  for (int i = order; i < static_cast<int>(c.size()); ++i) d.push_back(c[i] * falling_factorial(i, order));
  return d;
}

std::vector<double> shifted(std::span<const double> c, double shift) {
  // q_i = p^(i)(shift) / i!
  std::vector<double> q(c.size());
  double factorial = 1.0;
  for (int i = 0; i < static_cast<int>(c.size()); ++i) {
    if (i > 0) factorial *= i;
    q[i] = evaluate(c, shift, i) / factorial;
  }
  return q;
}

std::vector<double> real_roots(std::span<const double> c, double lo, double hi) {
  std::vector<double> roots;
  const int degree = degree_of(c);
  if (degree <= 0 || !(lo <= hi)) return roots;
  const std::span<const double> p = c.first(degree + 1);
  if (degree == 1) {
    const double x = -p[0] / p[1];
    if (x >= lo && x <= hi) roots.push_back(x);
    return roots;
  }
  // p is monotone between consecutive critical points, so each piece holds at most one root.
  const std::vector<double> dp = derivative(p);
  std::vector<double> points = real_roots(dp, lo, hi);
  points.insert(points.begin(), lo);
  points.push_back(hi);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double a = points[k];
    const double b = points[k + 1];
    const double pa = evaluate(p, a);
    const double pb = evaluate(p, b);
    if (pa == 0.0) {
      roots.push_back(a);
    } else if (pb != 0.0 && (pa < 0.0) != (pb < 0.0)) {
      roots.push_back(bisect(p, a, b, pa));
    }
  }
  if (evaluate(p, hi) == 0.0) roots.push_back(hi);
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  return roots;
}

}  // namespace trajan::polynomial
