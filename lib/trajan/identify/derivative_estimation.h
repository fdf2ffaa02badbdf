#pragma once

// Velocities and accelerations from sampled positions: a zero-phase Butterworth low-pass (applied forward and
// backward, so the phase of the signal is kept) and central differences, with the edges trimmed.

#include <Eigen/Core>
#include <vector>

namespace trajan {

struct FilterOptions {
  int order = 4;           // Butterworth order (>= 1); applied twice (forward, backward), so the magnitude squares
  double cutoff_hz = 0.0;  // [Hz] cut-off; 0: min(10 Hz, a fifth of the sample rate)
  int trim = -1;           // samples dropped at each end; -1: one cut-off period (sample_rate / cutoff)
  int decimate = 1;        // keep every decimate-th sample after filtering (>= 1)
  // Throws InvalidInput naming the option and the rule.
  void validate(double sample_rate) const;
  double effective_cutoff(double sample_rate) const;
};

// The Butterworth low-pass as second-order sections [b0 b1 b2 a1 a2] (a0 = 1), unit gain at DC (bilinear transform
// with pre-warping of the cut-off).
std::vector<Eigen::Matrix<double, 5, 1>> butterworth_sections(int order, double cutoff_hz, double sample_rate);

// Zero-phase filtering of each column, with odd-reflection padding and steady-state initial conditions at both ends.
Eigen::MatrixXd filtfilt(const std::vector<Eigen::Matrix<double, 5, 1>>& sections, const Eigen::MatrixXd& x);

// Central differences of each column on a uniform grid of step h (one-sided at the ends).
Eigen::MatrixXd central_difference(const Eigen::MatrixXd& x, double h);

struct EstimatedStates {
  std::vector<double> t;
  Eigen::MatrixXd q, qd, qdd, tau;  // rows: samples
};

// Filters q and tau alike (so torques and estimated accelerations share the filter's delay-free response), then
// differentiates; t must be uniformly sampled (within 1e-6 of the mean step). Throws InvalidInput otherwise.
EstimatedStates estimate_derivatives(const std::vector<double>& t, const Eigen::MatrixXd& q, const Eigen::MatrixXd& tau,
                                     const FilterOptions& options);

}  // namespace trajan
