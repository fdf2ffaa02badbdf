#pragma once

// Frenet-frame following (issue 9): the orientation R = [T N B] rides on the position path, T the unit tangent,
// N the principal normal, B = T x N the binormal; curvature kappa = |p' x p''| / |p'|^3 and torsion
// tau = (p' x p'') . p''' / |p' x p''|^2 (Frenet-Serret, the notes' formula). The body angular velocity is the
// Darboux vector in frame coordinates, |p'| (tau, 0, kappa).
//
// Degenerate points, by rule: where the path is at rest (|p'| below 1e-12 of its peak) T is the direction the path
// leaves in (the next sample's displacement; the previous one's at the end); there, and where the path is straight
// (|p' x p''| below 1e-9 of |p'|^3 over the path's scale), N is carried over from the previous sample, projected onto
// the plane perpendicular to T (parallel transport), with curvature and torsion taken as zero; at a straight start N
// is the unit vector perpendicular to T closest to the base axis least aligned with T. So the frame is always
// orthonormal.

#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/lie/se3_trajectory.h"

namespace trajan {

struct FrenetPoint {
  double curvature = 0.0;  // [1/m]
  double torsion = 0.0;    // [1/m]
  bool straight = false;   // N carried over (no curvature here)
};

// Samples at `rate_hz` of the position trajectory (3 "joints": x, y, z) with the Frenet orientation; the body angular
// acceleration is the central difference of the body angular velocity samples. `points`, when given, receives the
// curvature and torsion of each sample.
PoseSamples frenet_samples(const PiecewisePolynomial& position, double rate_hz,
                           std::vector<FrenetPoint>* points = nullptr);

}  // namespace trajan
