#pragma once

// Scalar polynomials in ascending coefficient order, p(x) = c[0] + c[1] x + ... + c[d] x^d.
// The few operations the piecewise polynomial and the generators need, kept free of allocation where it matters.

#include <array>
#include <span>
#include <vector>

namespace trajan::polynomial {

// d^order p / dx^order at x, by Horner's rule on the differentiated coefficients.
double evaluate(std::span<const double> c, double x, int order = 0);

// Coefficients of d^order p / dx^order (empty when order exceeds the degree).
std::vector<double> derivative(std::span<const double> c, int order = 1);
// The same into `out` (room for c.size() - order); returns how many.
int derivative_into(std::span<const double> c, int order, std::span<double> out);

// Coefficients of q(y) = p(y + shift): the same polynomial re-expanded about a new origin (Taylor shift).
std::vector<double> shifted(std::span<const double> c, double shift);

// Coefficients of p(inner(y)), of degree deg p * deg inner (Horner's rule on polynomials): a path q(s) timed by a
// polynomial s(t) is a polynomial in t.
std::vector<double> composed(std::span<const double> c, std::span<const double> inner);

// Every real root of p in [lo, hi], ascending, each to machine precision. Isolates the roots between the real roots
// of p' (where p is monotone) and solves each sign change by Newton's method safeguarded with bisection, so it
// works for any degree and clustered roots. A root
// of even multiplicity (no sign change) is reported only where p evaluates to exactly zero; for extremum search this
// is harmless, since p' keeps its sign there. The zero polynomial has no isolated roots: none are returned.
std::vector<double> real_roots(std::span<const double> c, double lo, double hi);
// The same into `roots` (room for the degree of p), without allocation up to degree 24; returns how many.
int real_roots_into(std::span<const double> c, double lo, double hi, std::span<double> roots);

// The same for a polynomial of degree at most 4, without allocation (the jerk-limited solver's inner loop): the roots
// in [lo, hi], ascending, written to `roots`; returns how many. Degree 4 by Ferrari's closed form (the resolvent
// cubic's largest root, two quadratic factors), each root near [lo, hi] polished by two Newton steps, after a
// Budan-Fourier test that returns at once where the sign counts of p's Taylor coefficients at lo and hi agree (no
// root there; a count within rounding of a zero coefficient is not trusted); a double root may come out as
// two close roots or, where rounding makes its factor's discriminant slightly negative, as one, and from a close
// pair, where p' vanishes between the two, a Newton step can jump to a point that is no root (the caller verifies:
// the solver integrates every candidate; a guard on the step lost roots the jumps had found). Lower degrees on the
// monotone pieces between the roots of p', each root by Newton's method safeguarded with bisection.
int real_roots_quartic(const std::array<double, 5>& c, double lo, double hi, std::array<double, 4>& roots);

}  // namespace trajan::polynomial
