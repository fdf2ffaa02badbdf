#pragma once

// Linear with circular blends (the notes' list of composite trajectories; the path MoveIt's time-optimal trajectory
// generation, Kunz & Stilman 2012, uses): in R^n, straight lines between the waypoints, joined at every via point by
// the circular arc tangent to both lines, then a speed profile along the path under per-axis velocity and acceleration
// limits.
//
// Geometry at via point p_k with unit directions u_in, u_out and turning angle alpha: the arc touches the lines at
// distance l = r tan(alpha / 2) from p_k and passes p_k at the deviation delta = r (1 / cos(alpha / 2) - 1). The
// blend is given by its radius r, or by the largest deviation delta (then l = delta sin(alpha/2) / (1 - cos(alpha/2))).
// l is capped at half of each adjacent segment so that arcs never overlap: a radius that does not fit is an error
// naming the via point and the largest radius that does; a deviation bound is then met with room to spare. Via
// points on a straight line need no arc; a via point that reverses the path (alpha = pi) has no tangent arc and is a
// stop.
//
// Speed profile: the path speed w(s) is constant on each arc, at most min_i vmax_i / A_i and sqrt(r amax_i / A_i)
// with A_i = sqrt(n_i^2 + u_i^2) the largest component of the arc's unit tangent or normal along axis i (a bound over
// the whole circle, so conservative on short arcs); on each line a trapezoid in w at the line's acceleration
// min_i amax_i / |u_i| and speed min_i vmax_i / |u_i|; the arc speeds are lowered by a forward and a backward pass
// until every line can change between them (the classic look-ahead feed planner). Velocity and acceleration limits
// hold on the continuous trajectory; jerk is not bounded: the curvature steps from 0 to 1 / r where a line meets an
// arc, and so does the acceleration (as LFPB's does).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "trajan/core/joint_limits.h"
#include "trajan/core/piecewise_polynomial.h"
#include "trajan/profiles/problem.h"

namespace trajan {

struct CircularBlendSize {
  std::optional<double> radius;     // [m | rad] the arc radius at every via point
  std::optional<double> deviation;  // [m | rad] the largest distance from a via point to the path
};

// One piece of the path, a line or an arc, parametrised by arc length s in [start_s, start_s + length].
struct PathPiece {
  double start_s = 0.0;
  double length = 0.0;
  // Line: from `start` along the unit `direction`. Arc: centre c, radius r, turning angle alpha; the point at angle
  // theta = (s - start_s) / r is c + r (sin(theta) direction - cos(theta) normal), `direction` the incoming line's,
  // `normal` the unit vector from the arc's start towards c.
  bool is_arc = false;
  Eigen::VectorXd start, direction, normal, centre;
  double radius = 0.0, angle = 0.0;
  int via_point = -1;  // arcs: the waypoint they blend
};

class LinearCircularPath {
 public:
  // points: (waypoints x axes), consecutive points distinct. Throws InvalidInput naming the via point.
  LinearCircularPath(const Eigen::MatrixXd& points, const CircularBlendSize& size);

  double length() const { return pieces_.back().start_s + pieces_.back().length; }
  const std::vector<PathPiece>& pieces() const { return pieces_; }
  // d^order p / ds^order (order 0 .. 3) on piece `piece` at arc length s.
  Eigen::VectorXd derivative(int piece, double s, int order) const;
  // The distance from waypoint k (a via point) to the path: the arc's deviation, 0 without an arc.
  double deviation(int waypoint) const;

 private:
  std::vector<PathPiece> pieces_;
  std::vector<double> deviations_;
};

// The speed profile: s(t) as a piecewise quadratic (one segment per speed phase) and the path piece each segment
// lies on. Limits must be finite for velocity and acceleration (jerk is not used); throws InvalidInput naming the axis.
struct PathSpeedLaw {
  PiecewisePolynomial arc_length;
  std::vector<int> piece_of_segment;
};
PathSpeedLaw plan_path_speed(const LinearCircularPath& path, const JointLimits& limits);

// The path with its speed profile.
class LinearCircularTrajectory {
 public:
  LinearCircularTrajectory(LinearCircularPath path, const JointLimits& limits)
      : path_(std::move(path)), law_(plan_path_speed(path_, limits)) {}

  const LinearCircularPath& path() const { return path_; }
  const PiecewisePolynomial& arc_length() const { return law_.arc_length; }
  const PathSpeedLaw& speed_law() const { return law_; }
  double duration() const { return law_.arc_length.duration(); }
  // Position to jerk along every axis at t, from the path's derivatives and the chain rule:
  //   x' = p' w, x'' = p'' w^2 + p' w', x''' = p''' w^3 + 3 p'' w w' (w' piecewise constant).
  std::array<Eigen::VectorXd, 4> derivatives(double t) const;
  Eigen::VectorXd derivative(double t, int order) const { return derivatives(t)[static_cast<std::size_t>(order)]; }
  TrajectorySamples sample(double rate_hz) const;

 private:
  LinearCircularPath path_;
  PathSpeedLaw law_;
};

// The problem's linear-circular trajectory: its waypoints in R^n (the joints are the axes), blend radius or deviation,
// velocity and acceleration limits. It chooses its own times and runs rest to rest: waypoint times, velocities and
// accelerations are refused (InvalidInput naming the waypoint), as are waypoints closer than rounding.
LinearCircularTrajectory linear_circular(const Problem& problem);

}  // namespace trajan
