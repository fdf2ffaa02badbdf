#pragma once

// Checks shared by the generator tests: boundary conditions, continuity at breaks, derivatives against finite
// differences and limits at exact extrema. Each returns a description of the first failure (empty on success), so a
// seeded random test can print it beside the input that caused it.

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <string>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"
#include "trajan/core/polynomial.h"

namespace trajan::test {

// |a - b| <= tol * max(1, |a|, |b|)
inline bool close(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({1.0, std::abs(a), std::abs(b)});
}

// d^order q at t equals `expected` (per joint) within tol.
inline std::string check_state(const PiecewisePolynomial& p, double t, int order, const Eigen::VectorXd& expected,
                               double tol, const char* what) {
  const Eigen::VectorXd got = p.derivative(t, order);
  for (int i = 0; i < got.size(); ++i) {
    if (!close(got[i], expected[i], tol)) {
      std::ostringstream m;
      m << what << ": joint " << i + 1 << " derivative " << order << " at t = " << t << " is " << got[i]
        << ", expected " << expected[i];
      return m.str();
    }
  }
  return {};
}

// Derivatives 0 .. max_order continuous at every interior break: left and right values agree within tol, relative
// to the trajectory's own scale of that derivative.
inline std::string check_continuity(const PiecewisePolynomial& p, int max_order, double tol) {
  for (int order = 0; order <= max_order; ++order) {
    const std::vector<PeakValue> peaks = p.peak_abs(order);
    for (int k = 1; k < p.num_segments(); ++k) {
      const double t = p.breaks()[k];
      const Eigen::VectorXd left = p.derivative_on_segment(k - 1, t, order);
      const Eigen::VectorXd right = p.derivative_on_segment(k, t, order);
      for (int i = 0; i < left.size(); ++i) {
        if (std::abs(left[i] - right[i]) > tol * std::max(1.0, peaks[i].value)) {
          std::ostringstream m;
          m << "derivative " << order << " of joint " << i + 1 << " jumps at break " << k << " (t = " << t
            << "): " << left[i] << " -> " << right[i];
          return m.str();
        }
      }
    }
  }
  return {};
}

// Derivatives 1..3 at a few points inside each segment against central differences of the derivative below. The
// differences are taken in the segment's local time, so that a late break (t = 60 s) does not drown a short
// segment's step in the rounding of t.
inline std::string check_derivatives_by_finite_differences(const PiecewisePolynomial& p) {
  for (int k = 0; k < p.num_segments(); ++k) {
    const double length = p.breaks()[k + 1] - p.breaks()[k];
    const double h = 1e-5 * length;
    for (int i = 0; i < p.num_joints(); ++i) {
      const std::span<const double> c = p.coefficients(k, i);
      for (double s : {0.25, 0.5, 0.75}) {
        const double tau = s * length;
        for (int order = 1; order <= 3; ++order) {
          const double exact = p.derivative_on_segment(k, p.breaks()[k] + tau, order)[i];
          const double fd = (polynomial::evaluate(c, tau + h, order - 1) -
                             polynomial::evaluate(c, tau - h, order - 1)) / (2.0 * h);
          // Scale: the size of this derivative as the one below it varies over the segment.
          double scale = std::abs(exact);
          for (double x : {0.0, length}) scale = std::max(scale, std::abs(polynomial::evaluate(c, x, order - 1)) / length);
          if (std::abs(exact - fd) > 1e-6 * std::max(scale, 1e-300)) {
            std::ostringstream m;
            m << "derivative " << order << " of joint " << i + 1 << " at t = " << p.breaks()[k] + tau << " is "
              << exact << ", finite difference " << fd;
            return m.str();
          }
        }
      }
    }
  }
  return {};
}

// Peaks at exact extrema within the limits, relative tolerance tol. max_order: 2 checks v and a, 3 also jerk.
inline std::string check_limits(const PiecewisePolynomial& p, const JointLimits& limits, int max_order, double tol) {
  const Eigen::VectorXd* bound[] = {&limits.velocity, &limits.acceleration, &limits.jerk};
  for (int order = 1; order <= max_order; ++order) {
    const std::vector<PeakValue> peaks = p.peak_abs(order);
    for (int i = 0; i < p.num_joints(); ++i) {
      const double limit = (*bound[order - 1])[i];
      if (peaks[i].value > limit * (1.0 + tol)) {
        std::ostringstream m;
        m << "joint " << i + 1 << " peak of derivative " << order << " is " << peaks[i].value << " at t = "
          << peaks[i].time << ", above the limit " << limit;
        return m.str();
      }
    }
  }
  return {};
}

}  // namespace trajan::test
