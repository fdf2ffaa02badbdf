#include "trajan/core/piecewise_polynomial.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/core/polynomial.h"

namespace trajan {
namespace {

// Breaks closer than this fraction of the trajectory's length are one break when joints are stacked: a few rounding
// errors of the sums that made them (a wider merge drops short pieces, and with them their change of acceleration).
constexpr double kBreakMergeTolerance = 16.0 * std::numeric_limits<double>::epsilon();
// The joints' spans must agree within this fraction: a joint's builder may drop a last piece of 1e-14 s.
constexpr double kSpanTolerance = 1e-12;
constexpr long long kMaxJointSamples = 10'000'000;

}  // namespace

PiecewisePolynomial::PiecewisePolynomial(std::vector<double> breaks, int num_joints, int degree,
                                         std::vector<double> coefficients)
    : breaks_(std::move(breaks)), num_joints_(num_joints), order_(degree + 1),
      coefficients_(std::move(coefficients)) {
  if (breaks_.size() < 2) throw InvalidInput("a piecewise polynomial needs at least two breaks");
  if (num_joints_ < 1) throw InvalidInput("a piecewise polynomial needs at least one joint");
  if (degree < 0) throw InvalidInput("a piecewise polynomial needs a degree of at least 0");
  for (std::size_t k = 0; k < breaks_.size(); ++k) {
    if (!std::isfinite(breaks_[k])) {
      std::ostringstream m;
      m << "break " << k << " of a piecewise polynomial is " << breaks_[k] << ": must be finite";
      throw InvalidInput(m.str());
    }
    if (k > 0 && !(breaks_[k] > breaks_[k - 1])) {
      std::ostringstream m;
      m << "breaks of a piecewise polynomial must increase strictly: break " << k << " = " << breaks_[k]
        << " follows " << breaks_[k - 1];
      throw InvalidInput(m.str());
    }
  }
  const std::size_t expected = static_cast<std::size_t>(num_segments()) * num_joints_ * order_;
  if (coefficients_.size() != expected) {
    std::ostringstream m;
    m << "a piecewise polynomial with " << num_segments() << " segments, " << num_joints_ << " joints and degree "
      << degree << " needs " << expected << " coefficients, got " << coefficients_.size();
    throw InvalidInput(m.str());
  }
}

PiecewisePolynomial PiecewisePolynomial::constant(const Eigen::VectorXd& position, double start, double end) {
  return PiecewisePolynomial({start, end}, static_cast<int>(position.size()), 0,
                             std::vector<double>(position.data(), position.data() + position.size()));
}

PiecewisePolynomial PiecewisePolynomial::stack(const std::vector<PiecewisePolynomial>& per_joint) {
  if (per_joint.empty()) throw InvalidInput("stacking needs at least one trajectory");
  const double start = per_joint.front().start_time();
  const double end = per_joint.front().end_time();
  const double tolerance = kBreakMergeTolerance * std::max(1.0, end - start);
  const double span_tolerance = kSpanTolerance * std::max(1.0, end - start);
  std::vector<double> all_breaks;
  int order = 1;
  for (std::size_t i = 0; i < per_joint.size(); ++i) {
    const PiecewisePolynomial& p = per_joint[i];
    if (p.num_joints() != 1 || std::abs(p.start_time() - start) > span_tolerance ||
        std::abs(p.end_time() - end) > span_tolerance) {
      std::ostringstream m;
      m << "cannot stack joint " << i + 1 << ": it spans [" << p.start_time() << ", " << p.end_time() << "] with "
        << p.num_joints() << " joints; expected one joint over [" << start << ", " << end << "]";
      throw InvalidInput(m.str());
    }
    all_breaks.insert(all_breaks.end(), p.breaks_.begin(), p.breaks_.end());
    order = std::max(order, p.order_);
  }
  std::sort(all_breaks.begin(), all_breaks.end());
  std::vector<double> breaks;
  for (double b : all_breaks) {
    if (b <= start + tolerance || b >= end - tolerance) continue;
    if (breaks.empty() || b - breaks.back() > tolerance) breaks.push_back(b);
  }
  breaks.insert(breaks.begin(), start);
  breaks.push_back(end);

  const int joints = static_cast<int>(per_joint.size());
  const int segments = static_cast<int>(breaks.size()) - 1;
  std::vector<double> coefficients(static_cast<std::size_t>(segments) * joints * order, 0.0);
  for (int k = 0; k < segments; ++k) {
    const double middle = 0.5 * (breaks[k] + breaks[k + 1]);
    for (int i = 0; i < joints; ++i) {
      const PiecewisePolynomial& p = per_joint[i];
      const int source = p.segment_index(middle);
      const std::vector<double> c = polynomial::shifted(p.coefficients(source, 0), breaks[k] - p.breaks_[source]);
      std::copy(c.begin(), c.end(), coefficients.begin() + (static_cast<std::size_t>(k) * joints + i) * order);
    }
  }
  return PiecewisePolynomial(std::move(breaks), joints, order - 1, std::move(coefficients));
}

std::span<const double> PiecewisePolynomial::coefficients(int segment, int joint) const {
  return {coefficients_.data() + (static_cast<std::size_t>(segment) * num_joints_ + joint) * order_,
          static_cast<std::size_t>(order_)};
}

int PiecewisePolynomial::segment_index(double t) const {
  const auto it = std::upper_bound(breaks_.begin() + 1, breaks_.end() - 1, t);
  return static_cast<int>(it - breaks_.begin()) - 1;
}

Eigen::VectorXd PiecewisePolynomial::derivative(double t, int order) const {
  return derivative_on_segment(segment_index(t), t, order);
}

Eigen::VectorXd PiecewisePolynomial::derivative_on_segment(int segment, double t, int order) const {
  Eigen::VectorXd out(num_joints_);
  const double tau = t - breaks_[segment];
  for (int i = 0; i < num_joints_; ++i) out[i] = polynomial::evaluate(coefficients(segment, i), tau, order);
  return out;
}

TrajectorySamples PiecewisePolynomial::sample(double rate_hz) const {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz)) {
    std::ostringstream m;
    m << "sample rate " << rate_hz << " Hz must be positive and finite";
    throw InvalidInput(m.str());
  }
  const double period = 1.0 / rate_hz;
  // The grid t0 + k / rate, plus the end time itself unless the grid lands on it (to 1e-9 of a period).
  const double grid = std::floor(duration() * rate_hz + 1e-9) + 1.0;
  if (!(grid < 1e15)) {
    std::ostringstream m;
    m << "sampling " << duration() << " s at " << rate_hz << " Hz gives too many samples";
    throw InvalidInput(m.str());
  }
  const long long grid_points = static_cast<long long>(grid);
  const bool add_end = (grid_points - 1) * period < duration() - 1e-9 * period;
  const long long count = grid_points + (add_end ? 1 : 0);
  // Refuse before allocating: ten million joint-samples is ~1.3 GB of doubles and more as CSV text.
  if (count * num_joints_ > kMaxJointSamples) {
    std::ostringstream m;
    m << "sampling " << duration() << " s at " << rate_hz << " Hz gives " << count << " samples of " << num_joints_
      << " joints, more than the " << kMaxJointSamples << " joint-samples trajan writes; lower the rate";
    throw InvalidInput(m.str());
  }

  TrajectorySamples s;
  s.t.resize(count);
  for (auto& d : s.derivative) d.resize(count, num_joints_);
  int segment = 0;
  const int last_segment = num_segments() - 1;
  for (long long n = 0; n < count; ++n) {
    const double t = (n < grid_points) ? start_time() + static_cast<double>(n) * period : end_time();
    while (segment < last_segment && t >= breaks_[segment + 1]) ++segment;
    s.t[n] = t;
    const double tau = t - breaks_[segment];
    const double* c = coefficients_.data() + static_cast<std::size_t>(segment) * num_joints_ * order_;
    for (int i = 0; i < num_joints_; ++i, c += order_) {
      // Horner for q, qd, qdd and qddd together: one pass over the coefficients per derivative.
      double q = 0.0, qd = 0.0, qdd = 0.0, qddd = 0.0;
      for (int p = order_ - 1; p >= 0; --p) {
        qddd = qddd * tau + 3.0 * qdd;
        qdd = qdd * tau + 2.0 * qd;
        qd = qd * tau + q;
        q = q * tau + c[p];
      }
      s.derivative[0](n, i) = q;
      s.derivative[1](n, i) = qd;
      s.derivative[2](n, i) = qdd;
      s.derivative[3](n, i) = qddd;
    }
  }
  return s;
}

std::vector<PeakValue> PiecewisePolynomial::peak_abs(int order) const {
  std::vector<PeakValue> peaks(num_joints_);
  std::vector<double> next(order_), candidates(order_ + 2);  // reused by every segment: no allocation inside
  for (int k = 0; k < num_segments(); ++k) {
    const double length = breaks_[k + 1] - breaks_[k];
    for (int i = 0; i < num_joints_; ++i) {
      const std::span<const double> c = coefficients(k, i);
      const int terms = polynomial::derivative_into(c, order + 1, next);
      int count = polynomial::real_roots_into(std::span<const double>(next).first(terms), 0.0, length, candidates);
      candidates[count++] = 0.0;
      candidates[count++] = length;
      for (const double tau : std::span<const double>(candidates).first(count)) {
        const double v = std::abs(polynomial::evaluate(c, tau, order));
        if (v > peaks[i].value) peaks[i] = {v, breaks_[k] + tau};
      }
    }
  }
  return peaks;
}

std::vector<double> PiecewisePolynomial::max_jump(int order) const {
  std::vector<double> jumps(num_joints_, 0.0);
  for (int k = 1; k < num_segments(); ++k) {
    const double length = breaks_[k] - breaks_[k - 1];
    for (int i = 0; i < num_joints_; ++i) {
      const double before = polynomial::evaluate(coefficients(k - 1, i), length, order);
      const double after = polynomial::evaluate(coefficients(k, i), 0.0, order);
      jumps[i] = std::max(jumps[i], std::abs(after - before));
    }
  }
  return jumps;
}

std::vector<double> PiecewisePolynomial::integral_of_squared(int order) const {
  std::vector<double> integrals(num_joints_, 0.0);
  for (int k = 0; k < num_segments(); ++k) {
    const double length = breaks_[k + 1] - breaks_[k];
    for (int i = 0; i < num_joints_; ++i) {
      const std::vector<double> d = polynomial::derivative(coefficients(k, i), order);
      // integral_0^L (sum_p d_p x^p)^2 dx = sum_{p,r} d_p d_r L^(p+r+1) / (p + r + 1)
      for (std::size_t p = 0; p < d.size(); ++p) {
        for (std::size_t r = 0; r < d.size(); ++r) {
          const double power = static_cast<double>(p + r + 1);
          integrals[i] += d[p] * d[r] * std::pow(length, power) / power;
        }
      }
    }
  }
  return integrals;
}

PiecewisePolynomial PiecewisePolynomial::time_scaled(double factor) const {
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    std::ostringstream m;
    m << "time scale factor " << factor << " must be positive and finite";
    throw InvalidInput(m.str());
  }
  std::vector<double> breaks(breaks_.size());
  for (std::size_t k = 0; k < breaks_.size(); ++k) breaks[k] = start_time() + factor * (breaks_[k] - start_time());
  std::vector<double> coefficients = coefficients_;
  for (std::size_t n = 0; n < coefficients.size(); ++n) {
    coefficients[n] /= std::pow(factor, static_cast<double>(n % order_));
  }
  return PiecewisePolynomial(std::move(breaks), num_joints_, degree(), std::move(coefficients));
}

PiecewisePolynomial PiecewisePolynomial::shifted_to(double start) const {
  std::vector<double> breaks = breaks_;
  for (double& b : breaks) b += start - start_time();
  return PiecewisePolynomial(std::move(breaks), num_joints_, degree(), coefficients_);
}

PiecewisePolynomial PiecewisePolynomial::followed_by(const PiecewisePolynomial& next) const {
  if (next.num_joints_ != num_joints_) {
    std::ostringstream m;
    m << "cannot join a trajectory of " << next.num_joints_ << " joints to one of " << num_joints_;
    throw InvalidInput(m.str());
  }
  const int order = std::max(order_, next.order_);
  std::vector<double> breaks = breaks_, coefficients;
  coefficients.reserve(static_cast<std::size_t>(num_segments() + next.num_segments()) * num_joints_ * order);
  const auto append_segment = [&](const PiecewisePolynomial& part, int k) {
    for (int i = 0; i < num_joints_; ++i) {
      const std::span<const double> c = part.coefficients(k, i);
      coefficients.insert(coefficients.end(), c.begin(), c.end());
      coefficients.insert(coefficients.end(), order - part.order_, 0.0);
    }
  };
  for (int k = 0; k < num_segments(); ++k) append_segment(*this, k);
  // Shifted to a later time, a piece shorter than its rounding there has no length: it is dropped (a 3.5e-15 s
  // piece of a segment, appended at 6924 s, left two equal breaks).
  for (int k = 0; k < next.num_segments(); ++k) {
    const double end = end_time() + (next.breaks_[k + 1] - next.start_time());
    if (!(end > breaks.back())) continue;
    breaks.push_back(end);
    append_segment(next, k);
  }
  return PiecewisePolynomial(std::move(breaks), num_joints_, order - 1, std::move(coefficients));
}

}  // namespace trajan
