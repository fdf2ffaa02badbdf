#include "trajan/profiles/linear_circular.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/core/segment_builder.h"

namespace trajan {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Turning angles below this are straight through (no arc); within it of pi, a reversal (a stop).
constexpr double kStraight = 1e-12;
constexpr double kReversal = 1e-9;
// SegmentBuilder's own rule for phases too short to keep, mirrored so that every kept segment knows its piece.
constexpr double kShortestPhase = 1e-14;

std::string waypoint_name(int k) { return "waypoints[" + std::to_string(k) + "]"; }

// A line; one shorter than rounding (two arcs that just fit between their via points) is a point.
PathPiece line(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double start_s) {
  PathPiece p;
  p.start_s = start_s;
  p.start = from;
  p.length = (to - from).norm();
  if (p.length <= 1e-12 * (1.0 + from.norm())) p.length = 0.0;
  p.direction = p.length > 0.0 ? Eigen::VectorXd((to - from) / p.length) : Eigen::VectorXd::Zero(from.size());
  return p;
}

// min_i bound_i / |component_i|: the largest path speed (or acceleration) that keeps every axis within its bound.
double along(const Eigen::VectorXd& bound, const Eigen::VectorXd& component) {
  double best = kInfinity;
  for (int i = 0; i < bound.size(); ++i) {
    if (component[i] != 0.0) best = std::min(best, bound[i] / std::abs(component[i]));
  }
  return best;
}

// The arc's speed bound: A_i = sqrt(n_i^2 + u_i^2) bounds |tangent_i| and |normal_i| over the whole circle.
double arc_speed_limit(const PathPiece& arc, const JointLimits& limits) {
  const Eigen::VectorXd amplitude = (arc.direction.array().square() + arc.normal.array().square()).sqrt();
  double w = along(limits.velocity, amplitude);
  for (int i = 0; i < amplitude.size(); ++i) {
    if (amplitude[i] > 0.0) w = std::min(w, std::sqrt(arc.radius * limits.acceleration[i] / amplitude[i]));
  }
  return w;
}

}  // namespace

LinearCircularPath::LinearCircularPath(const Eigen::MatrixXd& points, const CircularBlendSize& size) {
  const int n = static_cast<int>(points.rows()) - 1;
  if (n < 1) throw InvalidInput("linear-circular needs at least two waypoints");
  if (n > 1 && size.radius.has_value() == size.deviation.has_value()) {
    throw InvalidInput("linear-circular needs blend.radius or blend.deviation (one of them) for its via points");
  }
  for (const std::optional<double>& given : {size.radius, size.deviation}) {
    if (given && !(*given > 0.0 && std::isfinite(*given))) {
      std::ostringstream m;
      m << "linear-circular blend " << (given == size.radius ? "radius " : "deviation ") << *given
        << " must be positive and finite";
      throw InvalidInput(m.str());
    }
  }
  std::vector<Eigen::VectorXd> u;
  std::vector<double> L;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd d = (points.row(k + 1) - points.row(k)).transpose();
    L.push_back(d.norm());
    if (!(L.back() > 0.0)) throw InvalidInput(waypoint_name(k + 1) + " equals " + waypoint_name(k) + ": no direction");
    u.push_back(d / L.back());
  }
  deviations_.assign(static_cast<std::size_t>(n) + 1, 0.0);
  Eigen::VectorXd cursor = points.row(0).transpose();  // where the current line starts
  double s = 0.0;
  const auto emit = [&](PathPiece piece) {
    if (!piece.is_arc && piece.length == 0.0) return;  // two arcs that just fit: they touch
    s += piece.length;
    pieces_.push_back(std::move(piece));
  };
  for (int k = 1; k < n; ++k) {
    const Eigen::VectorXd& in = u[k - 1];
    const Eigen::VectorXd& out = u[k];
    const double alpha = 2.0 * std::atan2((out - in).norm(), (out + in).norm());
    const Eigen::VectorXd p = points.row(k).transpose();
    if (alpha < kStraight) continue;  // the line goes straight on
    if (alpha > M_PI - kReversal) {   // a reversal: the lines meet at p, where the path stops
      emit(line(cursor, p, s));
      cursor = p;
      continue;
    }
    const double half = alpha / 2.0;
    const double room = std::min(L[k - 1], L[k]) / 2.0;  // arcs at neighbouring via points never overlap
    double tangent = size.radius ? *size.radius * std::tan(half)
                                 : *size.deviation * std::sin(half) / (1.0 - std::cos(half));
    if (size.radius && tangent > room * (1.0 + 1e-12)) {
      std::ostringstream m;
      m << "blend radius " << *size.radius << " does not fit at " << waypoint_name(k) << ": the arc would touch the "
        << "lines " << tangent << " from it, more than half the shorter adjacent segment (" << room
        << "); the largest radius that fits there is " << room / std::tan(half);
      throw InvalidInput(m.str());
    }
    tangent = size.radius ? tangent : std::min(tangent, room);
    PathPiece arc;
    arc.is_arc = true;
    arc.via_point = k;
    arc.radius = size.radius ? *size.radius : tangent / std::tan(half);
    arc.angle = alpha;
    arc.start = p - tangent * in;
    arc.direction = in;
    arc.normal = (out - out.dot(in) * in).normalized();
    arc.centre = arc.start + arc.radius * arc.normal;
    arc.length = arc.radius * alpha;
    deviations_[static_cast<std::size_t>(k)] = arc.radius * (1.0 / std::cos(half) - 1.0);
    emit(line(cursor, arc.start, s));
    arc.start_s = s;
    emit(arc);
    cursor = p + tangent * out;
  }
  emit(line(cursor, points.row(n).transpose(), s));
}

Eigen::VectorXd LinearCircularPath::derivative(int piece, double s, int order) const {
  const PathPiece& p = pieces_[static_cast<std::size_t>(piece)];
  const double sigma = s - p.start_s;
  if (!p.is_arc) {
    if (order == 0) return p.start + sigma * p.direction;
    return order == 1 ? p.direction : Eigen::VectorXd(Eigen::VectorXd::Zero(p.start.size()));
  }
  const double theta = sigma / p.radius, c = std::cos(theta), sn = std::sin(theta);
  switch (order) {
    case 0: return p.centre + p.radius * (sn * p.direction - c * p.normal);
    case 1: return c * p.direction + sn * p.normal;
    case 2: return (-sn * p.direction + c * p.normal) / p.radius;
    default: return (-c * p.direction - sn * p.normal) / (p.radius * p.radius);
  }
}

double LinearCircularPath::deviation(int waypoint) const { return deviations_.at(static_cast<std::size_t>(waypoint)); }

PathSpeedLaw plan_path_speed(const LinearCircularPath& path, const JointLimits& limits) {
  for (int i = 0; i < limits.num_joints(); ++i) {
    if (!std::isfinite(limits.velocity[i]) || !std::isfinite(limits.acceleration[i])) {
      std::ostringstream m;
      m << "linear-circular needs finite velocity and acceleration limits; axis " << i + 1 << " has "
        << limits.velocity[i] << " and " << limits.acceleration[i];
      throw InvalidInput(m.str());
    }
  }
  const std::vector<PathPiece>& pieces = path.pieces();
  const std::size_t P = pieces.size();
  // Speed caps at the junctions (junction j starts piece j): each adjacent piece's own, 0 at the ends and at a
  // reversal (two lines meeting).
  std::vector<double> w(P + 1, kInfinity), line_speed(P), line_acceleration(P);
  for (std::size_t j = 0; j < P; ++j) {
    const PathPiece& p = pieces[j];
    const double cap = p.is_arc ? arc_speed_limit(p, limits) : along(limits.velocity, p.direction);
    if (!p.is_arc) {
      line_speed[j] = cap;
      line_acceleration[j] = along(limits.acceleration, p.direction);
    }
    w[j] = std::min(w[j], cap);
    w[j + 1] = std::min(w[j + 1], cap);
    if (j > 0 && !p.is_arc && !pieces[j - 1].is_arc) w[j] = 0.0;
  }
  w.front() = w.back() = 0.0;
  // Forward and backward passes: a line changes the speed by at most sqrt(w^2 + 2 a L); an arc keeps it.
  const auto reachable = [&](std::size_t j, double from) {
    if (pieces[j].is_arc) return from;
    return std::sqrt(from * from + 2.0 * line_acceleration[j] * pieces[j].length);
  };
  for (std::size_t j = 0; j < P; ++j) w[j + 1] = std::min(w[j + 1], reachable(j, w[j]));
  for (std::size_t j = P; j-- > 0;) w[j] = std::min(w[j], reachable(j, w[j + 1]));

  SegmentBuilder law(0.0, kShortestPhase);
  std::vector<int> piece_of_segment;
  const auto phase = [&](double duration, double s0, double w0, double acceleration, int piece) {
    if (!(duration > kShortestPhase)) return;
    law.add(duration, {s0, w0, acceleration / 2.0});
    piece_of_segment.push_back(piece);
  };
  for (std::size_t j = 0; j < P; ++j) {
    const PathPiece& p = pieces[j];
    const int piece = static_cast<int>(j);
    if (p.is_arc) {
      phase(p.length / w[j], p.start_s, w[j], 0.0, piece);
      continue;
    }
    // A trapezoid in w from w[j] to w[j + 1]: up at a, cruise at the peak, down at a.
    const double a = line_acceleration[j], w0 = w[j], w1 = w[j + 1];
    const double peak = std::min(line_speed[j], std::sqrt((2.0 * a * p.length + w0 * w0 + w1 * w1) / 2.0));
    const double up = (peak * peak - w0 * w0) / (2.0 * a), down = (peak * peak - w1 * w1) / (2.0 * a);
    const double cruise = std::max(p.length - up - down, 0.0);
    phase((peak - w0) / a, p.start_s, w0, a, piece);
    phase(cruise / peak, p.start_s + up, peak, 0.0, piece);
    phase((peak - w1) / a, p.start_s + up + cruise, peak, -a, piece);
  }
  return {law.build(), std::move(piece_of_segment)};
}

std::array<Eigen::VectorXd, 4> LinearCircularTrajectory::derivatives(double t) const {
  const PiecewisePolynomial& law = law_.arc_length;
  const int k = law.segment_index(t);
  const int piece = law_.piece_of_segment[static_cast<std::size_t>(k)];
  const double s = law.derivative_on_segment(k, t, 0)[0];
  const double w = law.derivative_on_segment(k, t, 1)[0], dw = law.derivative_on_segment(k, t, 2)[0];
  const Eigen::VectorXd p1 = path_.derivative(piece, s, 1), p2 = path_.derivative(piece, s, 2);
  return {path_.derivative(piece, s, 0), p1 * w, p2 * w * w + p1 * dw,
          path_.derivative(piece, s, 3) * w * w * w + 3.0 * p2 * w * dw};
}

TrajectorySamples LinearCircularTrajectory::sample(double rate_hz) const {
  TrajectorySamples out;
  out.t = law_.arc_length.sample(rate_hz).t;
  const int axes = static_cast<int>(path_.pieces().front().start.size());
  for (Eigen::MatrixXd& d : out.derivative) d.resize(out.t.size(), axes);
  for (int n = 0; n < out.t.size(); ++n) {
    const std::array<Eigen::VectorXd, 4> x = derivatives(out.t[n]);
    for (std::size_t order = 0; order < 4; ++order) out.derivative[order].row(n) = x[order].transpose();
  }
  return out;
}

LinearCircularTrajectory linear_circular(const Problem& problem) {
  problem.validate();
  for (std::size_t k = 0; k < problem.waypoints.size(); ++k) {
    const Waypoint& w = problem.waypoints[k];
    const std::string name = waypoint_name(static_cast<int>(k));
    if (k > 0 && w.t) throw InvalidInput(name + ".t is given, but profile linear-circular chooses its own times");
    if ((w.qd && !w.qd->isZero()) || (w.qdd && !w.qdd->isZero())) {
      throw InvalidInput(name + " has a velocity or acceleration, but profile linear-circular runs through the "
                         "waypoints on its own speed profile, from rest to rest");
    }
  }
  return LinearCircularTrajectory(
      LinearCircularPath(problem.positions(), {.radius = problem.blend_radius, .deviation = problem.blend_deviation}),
      problem.limits);
}

}  // namespace trajan
