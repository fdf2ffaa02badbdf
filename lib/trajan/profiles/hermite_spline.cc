#include "trajan/profiles/hermite_spline.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/core/polynomial.h"
#include "trajan/profiles/cubic.h"
#include "trajan/profiles/quintic.h"

namespace trajan {
namespace {

// Coefficients of one Hermite segment from x = [q(0), d1(0) .. dm(0), q(T), d1(T) .. dm(T)].
std::vector<double> hermite_coefficients(int m, const double* x, double T) {
  if (m == 1) {
    const auto c = cubic_coefficients(x[0], x[2] - x[0], x[1], x[3], T);
    return {c.begin(), c.end()};
  }
  const auto c = quintic_coefficients<double>(x[0], x[3] - x[0], x[1], x[4], x[2], x[5], T);
  return {c.begin(), c.end()};
}

// Derivatives m+1 .. 2m at both ends of a segment are linear in x: rows of `at_start` and `at_end`, by column.
struct EndDerivativeMaps {
  Eigen::MatrixXd at_start, at_end;  // m x (2m + 2)
};

EndDerivativeMaps end_derivative_maps(int m, double T) {
  EndDerivativeMaps maps{Eigen::MatrixXd(m, 2 * m + 2), Eigen::MatrixXd(m, 2 * m + 2)};
  for (int column = 0; column < 2 * m + 2; ++column) {
    std::vector<double> unit(2 * m + 2, 0.0);
    unit[column] = 1.0;
    const std::vector<double> c = hermite_coefficients(m, unit.data(), T);
    for (int r = 0; r < m; ++r) {
      maps.at_start(r, column) = polynomial::evaluate(c, 0.0, m + 1 + r);
      maps.at_end(r, column) = polynomial::evaluate(c, T, m + 1 + r);
    }
  }
  return maps;
}

void check_times(const std::vector<double>& times, std::size_t knots) {
  if (times.size() != knots || knots < 2) {
    std::ostringstream m;
    m << "a spline needs at least two knots and one time per knot (" << knots << " knots, " << times.size()
      << " times)";
    throw InvalidInput(m.str());
  }
  for (std::size_t k = 1; k < times.size(); ++k) {
    if (!(times[k] > times[k - 1])) {
      std::ostringstream m;
      m << "spline knot times must increase: t[" << k << "] = " << times[k] << " follows t[" << k - 1
        << "] = " << times[k - 1];
      throw InvalidInput(m.str());
    }
  }
}

}  // namespace

PiecewisePolynomial hermite_segments(int m, const std::vector<double>& times, const std::vector<Eigen::VectorXd>& q,
                                     const std::vector<Eigen::VectorXd>& v, const std::vector<Eigen::VectorXd>& a) {
  if (m != 1 && m != 2) throw InvalidInput("Hermite segments are cubic (m = 1) or quintic (m = 2)");
  check_times(times, q.size());
  if (v.size() != q.size() || (m == 2 && a.size() != q.size())) {
    throw InvalidInput("Hermite segments need a velocity (and, for quintics, an acceleration) at every knot");
  }
  const int joints = static_cast<int>(q.front().size());
  const int order = 2 * m + 2;
  const std::size_t segments = q.size() - 1;
  std::vector<double> coefficients;
  coefficients.reserve(segments * joints * order);
  std::vector<double> x(order);
  for (std::size_t k = 0; k < segments; ++k) {
    for (int i = 0; i < joints; ++i) {
      for (std::size_t end = 0; end < 2; ++end) {
        const std::size_t knot = k + end;
        x[end * (m + 1)] = q[knot][i];
        x[end * (m + 1) + 1] = v[knot][i];
        if (m == 2) x[end * (m + 1) + 2] = a[knot][i];
      }
      const std::vector<double> c = hermite_coefficients(m, x.data(), times[k + 1] - times[k]);
      coefficients.insert(coefficients.end(), c.begin(), c.end());
    }
  }
  return PiecewisePolynomial(times, joints, 2 * m + 1, std::move(coefficients));
}

PiecewisePolynomial smooth_hermite_spline(int m, const std::vector<double>& times, const Eigen::MatrixXd& q,
                                          SplineEnds ends, const std::vector<Eigen::VectorXd>& start,
                                          const std::vector<Eigen::VectorXd>& end) {
  if (m != 1 && m != 2) throw InvalidInput("smooth Hermite splines are cubic (m = 1) or quintic (m = 2)");
  const int knots = static_cast<int>(q.rows());
  const int joints = static_cast<int>(q.cols());
  check_times(times, static_cast<std::size_t>(knots));
  const int n = knots - 1;  // segments
  if (ends == SplineEnds::kClamped && (start.size() != static_cast<std::size_t>(m) ||
                                       end.size() != static_cast<std::size_t>(m))) {
    throw InvalidInput("a clamped spline needs the first m derivatives at both ends");
  }
  if (ends == SplineEnds::kPeriodic) {
    for (int i = 0; i < joints; ++i) {
      const double gap = std::abs(q(n, i) - q(0, i));
      if (gap > 1e-12 * std::max(1.0, q.col(i).cwiseAbs().maxCoeff())) {
        std::ostringstream msg;
        msg << "a periodic spline must end where it starts: joint " << i + 1 << " starts at " << q(0, i)
            << " and ends at " << q(n, i);
        throw InvalidInput(msg.str());
      }
    }
  }

  // Unknowns: derivatives 1..m at every knot whose derivatives are not given. Knot n is knot 0 when periodic.
  std::vector<int> first_unknown(knots, -1);
  int unknowns = 0;
  for (int k = 0; k < knots; ++k) {
    const bool given = ends == SplineEnds::kClamped && (k == 0 || k == n);
    if (ends == SplineEnds::kPeriodic && k == n) {
      first_unknown[k] = first_unknown[0];
    } else if (!given) {
      first_unknown[k] = unknowns;
      unknowns += m;
    }
  }
  // Scale time by the mean segment so that derivatives of different orders enter the system at comparable size.
  const double s = (times.back() - times.front()) / n;
  auto derivative_value = [&](int knot, int r, int joint) {  // a given derivative (clamped ends)
    return (knot == 0 ? start : end)[r - 1][joint];
  };

  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, joints);
  int row = 0;
  // Adds sign * (derivative m+1+r at one end of segment k) to equation `row`, for r = 0..m-1.
  auto add_segment_end = [&](int k, bool at_end, double sign, int first_row) {
    const double T = times[k + 1] - times[k];
    const EndDerivativeMaps maps = end_derivative_maps(m, T);
    const Eigen::MatrixXd& map = at_end ? maps.at_end : maps.at_start;
    for (int r = 0; r < m; ++r) {
      const double row_scale = sign * std::pow(s, m + 1 + r);
      for (int side = 0; side < 2; ++side) {
        const int knot = k + side;
        const double q_coefficient = row_scale * map(r, side * (m + 1));
        rhs.row(first_row + r) -= q_coefficient * q.row(knot);
        for (int d = 1; d <= m; ++d) {
          const double coefficient = row_scale * map(r, side * (m + 1) + d);
          if (first_unknown[knot] >= 0) {
            entries.emplace_back(first_row + r, first_unknown[knot] + d - 1, coefficient * std::pow(s, -d));
          } else {
            for (int i = 0; i < joints; ++i) rhs(first_row + r, i) -= coefficient * derivative_value(knot, d, i);
          }
        }
      }
    }
  };
  for (int k = 1; k < n; ++k, row += m) {  // continuity at via points
    add_segment_end(k - 1, true, 1.0, row);
    add_segment_end(k, false, -1.0, row);
  }
  if (ends == SplineEnds::kNatural) {
    add_segment_end(0, false, 1.0, row);
    row += m;
    add_segment_end(n - 1, true, 1.0, row);
    row += m;
  } else if (ends == SplineEnds::kPeriodic) {
    add_segment_end(n - 1, true, 1.0, row);
    add_segment_end(0, false, -1.0, row);
    row += m;
  }

  Eigen::MatrixXd solution(unknowns, joints);
  if (unknowns > 0) {
    Eigen::SparseMatrix<double> A(unknowns, unknowns);
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) throw InvalidInput("the spline's linear system is singular: " + lu.lastErrorMessage());
    solution = lu.solve(rhs);
  }

  std::vector<Eigen::VectorXd> positions(knots), derivatives[2];
  for (int d = 0; d < m; ++d) derivatives[d].assign(knots, Eigen::VectorXd(joints));
  for (int k = 0; k < knots; ++k) {
    positions[k] = q.row(k).transpose();
    for (int d = 1; d <= m; ++d) {
      for (int i = 0; i < joints; ++i) {
        derivatives[d - 1][k][i] = first_unknown[k] >= 0 ? solution(first_unknown[k] + d - 1, i) * std::pow(s, -d)
                                                         : derivative_value(k, d, i);
      }
    }
  }
  return hermite_segments(m, times, positions, derivatives[0], m == 2 ? derivatives[1] : std::vector<Eigen::VectorXd>{});
}

}  // namespace trajan
