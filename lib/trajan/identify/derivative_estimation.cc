#include "trajan/identify/derivative_estimation.h"

#include <cmath>
#include <complex>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {

void FilterOptions::validate(double sample_rate) const {
  if (order < 1 || order > 12) throw InvalidInput("filter order " + std::to_string(order) + " must lie in [1, 12]");
  const double fc = effective_cutoff(sample_rate);
  if (!(fc > 0.0) || !(fc < 0.5 * sample_rate)) {
    std::ostringstream m;
    m << "filter cut-off " << fc << " Hz must lie in (0, " << 0.5 * sample_rate << ") (half the sample rate)";
    throw InvalidInput(m.str());
  }
  if (decimate < 1) throw InvalidInput("decimate " + std::to_string(decimate) + " must be at least 1");
  if (trim < -1) throw InvalidInput("trim must be -1 (automatic) or a number of samples");
}

double FilterOptions::effective_cutoff(double sample_rate) const {
  return cutoff_hz > 0.0 ? cutoff_hz : std::min(10.0, 0.2 * sample_rate);
}

std::vector<Eigen::Matrix<double, 5, 1>> butterworth_sections(int order, double cutoff_hz, double sample_rate) {
  using C = std::complex<double>;
  const double fs2 = 2.0 * sample_rate;
  const double warped = fs2 * std::tan(M_PI * cutoff_hz / sample_rate);  // analog cut-off after pre-warping
  std::vector<Eigen::Matrix<double, 5, 1>> sections;
  // Analog poles warped * exp(i pi (2k + N + 1) / (2N)) in the left half plane; pair k with its conjugate.
  for (int k = 0; k < order / 2; ++k) {
    const C s = warped * std::exp(C(0.0, M_PI * (2.0 * k + order + 1.0) / (2.0 * order)));
    const C z = (fs2 + s) / (fs2 - s);  // bilinear transform
    const double a1 = -2.0 * z.real(), a2 = std::norm(z);
    const double gain = (1.0 + a1 + a2) / 4.0;  // zeros at z = -1 (double); unit gain at z = 1
    Eigen::Matrix<double, 5, 1> sec;
    sec << gain, 2.0 * gain, gain, a1, a2;
    sections.push_back(sec);
  }
  if (order % 2 == 1) {
    const double s = -warped;
    const double z = (fs2 + s) / (fs2 - s);
    const double gain = (1.0 - z) / 2.0;
    Eigen::Matrix<double, 5, 1> sec;
    sec << gain, gain, 0.0, -z, 0.0;
    sections.push_back(sec);
  }
  return sections;
}

namespace {

// One pass of the cascade (direct form II transposed), each section starting in its steady state for x[0].
Eigen::VectorXd cascade(const std::vector<Eigen::Matrix<double, 5, 1>>& sections, Eigen::VectorXd x) {
  for (const auto& s : sections) {
    const double b0 = s[0], b1 = s[1], b2 = s[2], a1 = s[3], a2 = s[4];
    const double x0 = x[0];  // unit DC gain: the steady output equals the input
    double z2 = b2 * x0 - a2 * x0;
    double z1 = b1 * x0 - a1 * x0 + z2;
    for (int n = 0; n < x.size(); ++n) {
      const double in = x[n];
      const double out = b0 * in + z1;
      z1 = b1 * in - a1 * out + z2;
      z2 = b2 * in - a2 * out;
      x[n] = out;
    }
  }
  return x;
}

}  // namespace

Eigen::MatrixXd filtfilt(const std::vector<Eigen::Matrix<double, 5, 1>>& sections, const Eigen::MatrixXd& x) {
  const int n = static_cast<int>(x.rows());
  const int pad = std::min(n - 1, 6 * static_cast<int>(sections.size()) * 2);
  Eigen::MatrixXd y(n, x.cols());
  for (int c = 0; c < x.cols(); ++c) {
    // Odd reflection about each end keeps the value and slope continuous there.
    Eigen::VectorXd padded(n + 2 * pad);
    for (int k = 0; k < pad; ++k) {
      padded[k] = 2.0 * x(0, c) - x(pad - k, c);
      padded[n + pad + k] = 2.0 * x(n - 1, c) - x(n - 2 - k, c);
    }
    padded.segment(pad, n) = x.col(c);
    Eigen::VectorXd forward = cascade(sections, padded);
    Eigen::VectorXd backward = cascade(sections, forward.reverse());
    y.col(c) = backward.reverse().segment(pad, n);
  }
  return y;
}

Eigen::MatrixXd central_difference(const Eigen::MatrixXd& x, double h) {
  const int n = static_cast<int>(x.rows());
  Eigen::MatrixXd d(n, x.cols());
  for (int k = 1; k + 1 < n; ++k) d.row(k) = (x.row(k + 1) - x.row(k - 1)) / (2.0 * h);
  d.row(0) = (x.row(1) - x.row(0)) / h;
  d.row(n - 1) = (x.row(n - 1) - x.row(n - 2)) / h;
  return d;
}

EstimatedStates estimate_derivatives(const std::vector<double>& t, const Eigen::MatrixXd& q, const Eigen::MatrixXd& tau,
                                     const FilterOptions& options) {
  const int n = static_cast<int>(t.size());
  if (n < 10) throw InvalidInput("estimating derivatives needs at least 10 samples");
  const double h = (t.back() - t.front()) / (n - 1);
  for (int k = 1; k < n; ++k) {
    if (std::abs(t[k] - t[k - 1] - h) > 1e-6 * h) {
      std::ostringstream m;
      m << "the log is not uniformly sampled (step " << t[k] - t[k - 1] << " s at row " << k + 1 << ", mean " << h
        << " s): derivatives cannot be estimated by filtering; log qd and qdd, or resample";
      throw InvalidInput(m.str());
    }
  }
  const double rate = 1.0 / h;
  options.validate(rate);
  const double fc = options.effective_cutoff(rate);
  const auto sections = butterworth_sections(options.order, fc, rate);
  const Eigen::MatrixXd qf = filtfilt(sections, q), tauf = filtfilt(sections, tau);
  const Eigen::MatrixXd qd = central_difference(qf, h), qdd = central_difference(qd, h);
  const int trim = options.trim >= 0 ? options.trim : static_cast<int>(std::ceil(rate / fc));
  if (n - 2 * trim < 10) throw InvalidInput("the log is too short for the filter: " + std::to_string(n) + " samples, " + std::to_string(trim) + " trimmed at each end");
  EstimatedStates e;
  std::vector<int> keep;
  for (int k = trim; k < n - trim; k += options.decimate) keep.push_back(k);
  const int m = static_cast<int>(keep.size());
  e.q.resize(m, q.cols()), e.qd.resize(m, q.cols()), e.qdd.resize(m, q.cols()), e.tau.resize(m, tau.cols());
  for (int r = 0; r < m; ++r) {
    e.t.push_back(t[keep[r]]);
    e.q.row(r) = qf.row(keep[r]);
    e.qd.row(r) = qd.row(keep[r]);
    e.qdd.row(r) = qdd.row(keep[r]);
    e.tau.row(r) = tauf.row(keep[r]);
  }
  return e;
}

}  // namespace trajan
