#include "trajan/path/linear_circular_path.h"

#include <algorithm>
#include <optional>

#include "trajan/path/timed_path.h"
#include "trajan/profiles/hermite_spline.h"

namespace trajan {

PiecewisePolynomial polynomial_path(const LinearCircularPath& path) {
  std::optional<PiecewisePolynomial> whole;
  for (int k = 0; k < static_cast<int>(path.pieces().size()); ++k) {
    const PathPiece& piece = path.pieces()[static_cast<std::size_t>(k)];
    const int parts = piece.is_arc ? std::max(1, static_cast<int>(std::ceil(piece.angle / kArcPieceAngle))) : 1;
    std::vector<double> s;
    std::vector<Eigen::VectorXd> q, dq, ddq;
    for (int j = 0; j <= parts; ++j) {
      // The piece's last point exactly at its end, where the next piece starts.
      const double at = j == parts ? piece.start_s + piece.length : piece.start_s + piece.length * j / parts;
      s.push_back(at);
      q.push_back(path.derivative(k, at, 0));
      dq.push_back(path.derivative(k, at, 1));
      ddq.push_back(path.derivative(k, at, 2));
    }
    const PiecewisePolynomial part = hermite_segments(2, s, q, dq, ddq);
    whole = whole ? whole->followed_by(part) : part;
  }
  return *whole;
}

PiecewisePolynomial polynomial_trajectory(const LinearCircularTrajectory& trajectory) {
  return compose_timing(polynomial_path(trajectory.path()), trajectory.arc_length());
}

}  // namespace trajan
