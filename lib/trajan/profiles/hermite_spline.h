#pragma once

// Piecewise Hermite polynomials: the shared mechanism behind the multipoint cubic (m = 1) and quintic (m = 2)
// trajectories. Each segment is the polynomial of degree 2m + 1 that meets q and its first m derivatives at both of
// its knots (the notes' cubic, and the quintic of erratum 1).

#include <Eigen/Core>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"

namespace trajan {

// Segment k joins knot k to k + 1 with the given values; v (and a, for m = 2) hold one vector per knot.
PiecewisePolynomial hermite_segments(int m, const std::vector<double>& times, const std::vector<Eigen::VectorXd>& q,
                                     const std::vector<Eigen::VectorXd>& v,
                                     const std::vector<Eigen::VectorXd>& a = {});

enum class SplineEnds {
  kClamped,   // derivatives 1..m given at both ends (velocity; and acceleration for quintics)
  kNatural,   // derivatives m+1..2m vanish at both ends (a = 0 for cubics; jerk = snap = 0 for quintics)
  kPeriodic,  // q_n = q_0, and derivatives 1..2m agree across the wrap
};

// The Hermite spline whose interior derivatives 1..m are chosen so that derivatives m+1..2m are continuous at every
// via point: for m = 1 the cubic spline with continuous acceleration (the notes' approach 3, a tridiagonal system in
// the via velocities; Biagiotti & Melchiorri §4.4); for m = 2 the quintic spline continuous up to the fourth
// derivative, which among interpolants with the same end conditions minimises the integral of squared jerk.
// q: (knots x joints). start/end: m vectors (derivative 1..m) used when ends == kClamped.
PiecewisePolynomial smooth_hermite_spline(int m, const std::vector<double>& times, const Eigen::MatrixXd& q,
                                          SplineEnds ends, const std::vector<Eigen::VectorXd>& start,
                                          const std::vector<Eigen::VectorXd>& end);

}  // namespace trajan
