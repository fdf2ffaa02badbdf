#include "trajan/core/polynomial.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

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

// Value and first derivative of p (ascending coefficients, at least one) at x.
inline void value_and_slope(std::span<const double> c, double x, double& p, double& dp) {
  p = c.back();
  dp = 0.0;
  for (int i = static_cast<int>(c.size()) - 2; i >= 0; --i) {
    dp = dp * x + p;
    p = p * x + c[i];
  }
}

// The root of p in [a, b], where p is monotone and pa, pb have opposite signs: Newton steps that stay inside the
// bracket and halve it at least as fast as bisection, else a bisection step; to the last bit.
double safeguarded_newton(std::span<const double> c, double a, double b, double pa) {
  double x = 0.5 * (a + b), previous_step = b - a;
  for (int iteration = 0; iteration < 200; ++iteration) {
    double p, dp;
    value_and_slope(c, x, p, dp);
    if (p == 0.0) return x;
    if ((p < 0.0) == (pa < 0.0)) {
      a = x;
    } else {
      b = x;
    }
    const double newton = dp != 0.0 ? x - p / dp : a - 1.0;
    double next;
    if (newton > a && newton < b && std::abs(newton - x) < 0.5 * previous_step) {
      next = newton;
    } else {
      next = 0.5 * (a + b);
    }
    previous_step = std::abs(next - x);
    if (next == x || b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b))) {
      return next;
    }
    x = next;
  }
  return x;
}

// The doubles the root isolation of a degree-d polynomial needs beside its output: the derivative's d coefficients,
// the critical points with both ends (d + 1), and the same for the derivative.
constexpr std::size_t isolation_scratch(int degree) {
  return degree <= 1 ? 0 : static_cast<std::size_t>(2 * degree + 1) + isolation_scratch(degree - 1);
}

// The real roots of p (exactly of its degree, >= 1) in [lo, hi], ascending, into `roots` (room for the degree):
// p is monotone between consecutive critical points (the roots of p'), so each piece holds at most one root, solved
// by safeguarded Newton; a quadratic in closed form.
int isolate_roots(std::span<const double> p, double lo, double hi, double* roots, double* scratch) {
  const int degree = static_cast<int>(p.size()) - 1;
  if (degree == 1) {
    const double x = -p[0] / p[1];
    if (!(x >= lo && x <= hi)) return 0;
    roots[0] = x;
    return 1;
  }
  if (degree == 2) {  // closed form, the root of larger magnitude first to avoid cancellation
    const double disc = p[1] * p[1] - 4.0 * p[2] * p[0];
    if (disc < 0.0) return 0;
    const double q = -0.5 * (p[1] + std::copysign(std::sqrt(disc), p[1]));
    std::array<double, 2> r{q / p[2], q != 0.0 ? p[0] / q : q / p[2]};
    if (r[0] > r[1]) std::swap(r[0], r[1]);
    int count = 0;
    for (int k = 0; k < 2; ++k) {
      if (r[k] >= lo && r[k] <= hi && (count == 0 || roots[count - 1] != r[k])) roots[count++] = r[k];
    }
    return count;
  }
  double* dp = scratch;
  for (int i = 1; i <= degree; ++i) dp[i - 1] = i * p[i];
  double* points = scratch + degree;
  points[0] = lo;
  const int critical = isolate_roots(std::span<const double>(dp, static_cast<std::size_t>(degree)), lo, hi,
                                     points + 1, scratch + 2 * degree + 1);
  points[critical + 1] = hi;
  int count = 0;
  const auto add = [&](double x) {
    if (count == 0 || roots[count - 1] != x) roots[count++] = x;
  };
  double pa = evaluate(p, lo);
  for (int k = 0; k <= critical; ++k) {
    const double a = points[k], b = points[k + 1], pb = evaluate(p, b);
    if (pa == 0.0) add(a);
    else if (pb != 0.0 && (pa < 0.0) != (pb < 0.0)) add(safeguarded_newton(p, a, b, pa));
    pa = pb;
  }
  if (pa == 0.0) add(hi);
  return count;
}

// Up to this degree the isolation runs in fixed storage (the trajectories' polynomials: degree 15 at most).
constexpr int kInlineDegree = 24;

// The roots of c (degree <= 4) in [lo, hi] by isolation, without allocation: the quartic's lower-degree cases, and
// the quartic itself where its closed form loses a root.
int roots_of_degree(const std::array<double, 5>& c, int degree, double lo, double hi, std::array<double, 4>& roots) {
  if (degree <= 0) return 0;
  std::array<double, isolation_scratch(4)> scratch;
  return isolate_roots(std::span(c).first(static_cast<std::size_t>(degree) + 1), lo, hi, roots.data(), scratch.data());
}

// The largest real root of the monic cubic x^3 + a x^2 + b x + c (trigonometric form when three are real, Cardano
// otherwise), polished by Newton's method. At a double root both f and f' vanish within rounding and a Newton step
// goes anywhere: Ferrari's resolvent of t^4 + c2 t^2 + c1 t (the jerk-limited solver's quartic between equal boundary
// velocities) has a double root at -c2 / 2, which a step moved from 1.87 to -0.14, and the quartic's root at 989 s
// was lost. A polishing step longer than 1e-3 (1 + |x|) is such a jump, and is not taken. A discriminant within
// rounding of zero takes the trigonometric form, since Cardano's gives the simple root only, which can be the smaller.
double largest_cubic_root(double a, double b, double c) {
  const double a3 = a / 3.0;
  const double p = b - a * a3, q = 2.0 * a3 * a3 * a3 - a3 * b + c;  // y^3 + p y + q, x = y - a/3
  double y;
  const double discriminant = 27.0 * q * q + 4.0 * p * p * p;
  if (p < 0.0 && discriminant <= 1e-12 * (27.0 * q * q - 4.0 * p * p * p)) {
    const double r = std::sqrt(-p / 3.0);
    const double cosine = std::clamp(3.0 * q / (2.0 * p * r), -1.0, 1.0);
    y = 2.0 * r * std::cos(std::acos(cosine) / 3.0);
  } else {
    const double d = std::sqrt(q * q / 4.0 + p * p * p / 27.0);
    y = std::cbrt(-q / 2.0 + d) + std::cbrt(-q / 2.0 - d);
  }
  double x = y - a3;
  for (int i = 0; i < 2; ++i) {
    const double f = ((x + a) * x + b) * x + c, df = (3.0 * x + 2.0 * a) * x + b;
    if (df == 0.0) break;
    const double step = f / df;
    if (!(std::abs(step) <= 1e-3 * (1.0 + std::abs(x)))) break;
    x -= step;
  }
  return x;
}

// The binary exponent of |x| (floor of log2 for a normal number; -1023 for zero and subnormals, 1024 for inf and
// NaN), and 2^e for |e| <= 1022: both from the IEEE 754 bits.
int binary_exponent(double x) {
  return static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff) - 1023;
}
double power_of_two(int e) { return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52); }

// Real roots of x^2 + s x + t, a negative discriminant of rounding size counted as a double root.
int quadratic_roots(double s, double t, double scale, std::array<double, 2>& r) {
  double disc = s * s - 4.0 * t;
  if (disc < 0.0) {
    if (disc < -1e-12 * scale) return 0;
    disc = 0.0;
  }
  const double q = -0.5 * (s + std::copysign(std::sqrt(disc), s));
  r = {q, q != 0.0 ? t / q : 0.0};
  return 2;
}

// The sign variations of the Taylor coefficients (p, p', p''/2, p'''/6, 1) of the monic quartic
// p(u) = u^4 + b u^3 + c u^2 + d u + e at x (by repeated synthetic division), or -1 where one of them is within
// rounding of zero, so that its sign, and the count, cannot be trusted. p(x) itself goes to `value_at_x` (NaN at an
// infinite x).
int taylor_sign_variations(double b, double c, double d, double e, double x, double& value_at_x) {
  value_at_x = std::numeric_limits<double>::quiet_NaN();
  if (x == std::numeric_limits<double>::infinity()) return 0;
  if (x == -std::numeric_limits<double>::infinity()) return 4;
  std::array<double, 5> value{1.0, b, c, d, e}, size{1.0, std::abs(b), std::abs(c), std::abs(d), std::abs(e)};
  const double ax = std::abs(x);
  for (int k = 0; k < 4; ++k) {
    for (int i = 1; i <= 4 - k; ++i) {
      value[i] += value[i - 1] * x;
      size[i] += size[i - 1] * ax;
    }
  }
  value_at_x = value[4];
  int variations = 0;
  for (int i = 1; i <= 4; ++i) {
    if (!(std::abs(value[i]) > 1e-12 * size[i])) return -1;
    variations += (value[i] > 0.0) != (value[i - 1] > 0.0);
  }
  return variations;
}

}  // namespace

int real_roots_quartic(const std::array<double, 5>& c, double lo, double hi, std::array<double, 4>& roots) {
  if (!(lo <= hi)) return 0;
  if (c[4] == 0.0) {
    int degree = 3;
    while (degree >= 0 && c[degree] == 0.0) --degree;
    return roots_of_degree(c, degree, lo, hi, roots);
  }
  // x = w u with w a power of two near the roots' magnitude (Fujiwara's bound), exact: the monic quartic in u has
  // coefficients of order one, so the closed form's rounding thresholds below are relative, whatever the roots'
  // scale (the jerk-limited solver's ramps can last 1e-5 s, where absolute thresholds took q for zero). The
  // exponents are read off the bits: ilogb and ldexp cost a fifth of the solver's time.
  const double b0 = c[3] / c[4], c0 = c[2] / c[4], d0 = c[1] / c[4], e0 = c[0] / c[4];
  const int exponent = std::clamp(std::max({binary_exponent(b0), binary_exponent(c0) / 2, binary_exponent(d0) / 3,
                                            binary_exponent(e0) / 4}),
                                  -255, 255);
  const double w = power_of_two(exponent), w1 = power_of_two(-exponent), w2 = w1 * w1;
  const double b = b0 * w1, cc = c0 * w2, d = d0 * w2 * w1, e = e0 * w2 * w2;
  // Budan-Fourier: p has at most V(lo) - V(hi) roots in (lo, hi], none where the counts agree (the jerk-limited
  // solver asks on ranges that mostly hold none: this skips the closed form in most of its calls).
  double at_lo_value, at_hi_value;  // the quartic in u at the ends: p's signs there (w > 0)
  const int at_lo = taylor_sign_variations(b, cc, d, e, lo * w1, at_lo_value),
            at_hi = taylor_sign_variations(b, cc, d, e, hi * w1, at_hi_value);
  if (at_lo >= 0 && at_lo == at_hi) return 0;
  // Ferrari: u = y - b/4 gives y^4 + p y^2 + q y + r.
  const double b4 = b / 4.0, b2 = b * b;
  const double p = cc - 3.0 * b2 / 8.0, q = d - b * cc / 2.0 + b2 * b / 8.0,
               r = e - b * d / 4.0 + b2 * cc / 16.0 - 3.0 * b2 * b2 / 256.0;
  const double scale = 1.0 + p * p + std::abs(q) + std::abs(r);
  std::array<double, 4> y{};
  int n = 0;
  std::array<double, 2> z{};
  if (std::abs(q) <= 1e-14 * scale) {  // biquadratic
    if (quadratic_roots(p, r, p * p + std::abs(r), z) == 2) {
      for (const double zk : z) {
        if (zk < -1e-12 * scale) continue;
        const double root = std::sqrt(std::max(zk, 0.0));
        y[n++] = root;
        y[n++] = -root;
      }
    }
  } else {
    // (y^2 + p/2 + m)^2 = 2 m (y - q / (4 m))^2 for the resolvent's root m > 0:
    // m^3 + p m^2 + (p^2/4 - r) m - q^2/8 = 0.
    const double m = largest_cubic_root(p, p * p / 4.0 - r, -q * q / 8.0);
    if (m > 0.0) {
      const double sq = std::sqrt(2.0 * m);
      for (const double sign : {1.0, -1.0}) {
        const double t = p / 2.0 + m - sign * q / (2.0 * sq);
        if (quadratic_roots(sign * sq, t, 2.0 * m + std::abs(t), z) == 2) y[n++] = z[0], y[n++] = z[1];
      }
    }
  }
  int count = 0;
  std::array<double, 4> found{};
  // Only roots near [lo, hi] are polished: two Newton steps move even a root of a near-multiple cluster (closed-form
  // error up to about eps^(1/4) of the scale w) by far less than 1e-3 w.
  const double reach = 1e-3 * w;
  for (int k = 0; k < n; ++k) {
    double x = (y[k] - b4) * w;
    if (!(x >= lo - reach && x <= hi + reach)) continue;
    // A root far below the scale carries the closed form's absolute error (eps w), which can exceed it: there the
    // quartic is its quadratic part c2 x^2 + c1 x + c0 within (x / w)^2, whose root nearest x starts the polish.
    if (std::abs(x) < reach && c[2] != 0.0) {
      std::array<double, 2> near{};
      if (quadratic_roots(c[1] / c[2], c[0] / c[2], 0.0, near) == 2) {
        x = std::abs(near[0] - x) < std::abs(near[1] - x) ? near[0] : near[1];
      }
    }
    for (int i = 0; i < 2; ++i) {  // Newton on the original quartic
      double f, df;
      value_and_slope(c, x, f, df);
      if (df == 0.0 || f == 0.0) break;
      x -= f / df;
    }
    if (x >= lo && x <= hi) found[count++] = x;
  }
  // The closed form loses roots far below the scale w: t^4 + 0.09 t^2 - 2.6e-10 t - 5.3e-20 (the jerk-limited
  // solver's, boundary states just off what one ramp reaches) has a root at 3.07e-9, whose trace in the resolvent
  // (m = 4.6e-17) vanishes in p / 2 + m - q / (2 sqrt(2 m)), leaving a pair of complex roots. The count in [lo, hi] is
  // odd exactly where the quartic changes sign between them: where the closed form's disagrees, the roots are
  // isolated by bracketing instead.
  if (at_lo_value != 0.0 && at_hi_value != 0.0 && std::isfinite(at_lo_value) && std::isfinite(at_hi_value) &&
      (count % 2 == 1) != ((at_lo_value < 0.0) != (at_hi_value < 0.0))) {
    return roots_of_degree(c, 4, lo, hi, roots);
  }
  for (int k = 1; k < count; ++k) {  // insertion sort of at most four
    for (int j = k; j > 0 && found[j] < found[j - 1]; --j) std::swap(found[j], found[j - 1]);
  }
  int distinct = 0;
  for (int k = 0; k < count; ++k) {
    if (distinct == 0 || found[k] != roots[distinct - 1]) roots[distinct++] = found[k];
  }
  return distinct;
}


double evaluate(std::span<const double> c, double x, int order) {
  double acc = 0.0;
  for (int i = static_cast<int>(c.size()) - 1; i >= order; --i) acc = acc * x + c[i] * falling_factorial(i, order);
  return acc;
}

int derivative_into(std::span<const double> c, int order, std::span<double> out) {
  int count = 0;
  for (int i = order; i < static_cast<int>(c.size()); ++i) out[count++] = c[i] * falling_factorial(i, order);
  return count;
}

std::vector<double> derivative(std::span<const double> c, int order) {
  std::vector<double> d(c.size());
  d.resize(static_cast<std::size_t>(derivative_into(c, order, d)));
  return d;
}

std::vector<double> composed(std::span<const double> c, std::span<const double> inner) {
  if (c.empty()) return {};
  const int d = static_cast<int>(c.size()) - 1, e = std::max(static_cast<int>(inner.size()) - 1, 0);
  std::vector<double> r(static_cast<std::size_t>(d * e + 1), 0.0), next(r.size());
  r[0] = c[d];
  int degree = 0;  // of r
  for (int p = d - 1; p >= 0; --p) {  // r <- r * inner + c[p]
    std::fill(next.begin(), next.end(), 0.0);
    for (int k = 0; k <= degree; ++k) {
      for (int m = 0; m <= e && m < static_cast<int>(inner.size()); ++m) next[k + m] += r[k] * inner[m];
    }
    next[0] += c[p];
    degree += e;
    r.swap(next);
  }
  return r;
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

int real_roots_into(std::span<const double> c, double lo, double hi, std::span<double> roots) {
  const int degree = degree_of(c);
  if (degree <= 0 || !(lo <= hi)) return 0;
  const std::span<const double> p = c.first(static_cast<std::size_t>(degree) + 1);
  if (degree <= kInlineDegree) {
    std::array<double, isolation_scratch(kInlineDegree)> scratch;
    return isolate_roots(p, lo, hi, roots.data(), scratch.data());
  }
  std::vector<double> scratch(isolation_scratch(degree));
  return isolate_roots(p, lo, hi, roots.data(), scratch.data());
}

std::vector<double> real_roots(std::span<const double> c, double lo, double hi) {
  std::vector<double> roots(c.size());
  roots.resize(static_cast<std::size_t>(real_roots_into(c, lo, hi, roots)));
  return roots;
}

}  // namespace trajan::polynomial
