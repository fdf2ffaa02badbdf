#include "program_following.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <optional>

#include "trajan/core/error.h"
#include "trajan/path/cartesian_path.h"
#include "trajan/path/jerk_limited_parameterisation.h"
#include "trajan/path/joint_path.h"
#include "trajan/path/problem_path.h"
#include "trajan/robot/kinematics.h"

namespace trajan::cli {
namespace {

constexpr double kIkSpacing = 1e-3;  // [m] along the tool path between IK samples

// The distance from p to the programmed moves first..last.
double distance_to_moves(const Eigen::Vector3d& p, const GcodeRun& run, std::size_t first, std::size_t last) {
  double d = INFINITY;
  for (std::size_t m = first + 1; m <= last; ++m) d = std::min(d, distance_to_move(p, run, m));
  return d;
}

Eigen::Matrix3d orientation(const io::GcodePoint& p, const Eigen::Matrix3d& default_rotation) {
  return p.oriented ? p.rotation() : default_rotation;
}

std::vector<Eigen::Vector3d> positions(const GcodeRun& run, std::size_t first, std::size_t last) {
  std::vector<Eigen::Vector3d> x;
  for (std::size_t k = first; k <= last; ++k) x.push_back(run.points[k].position);
  return x;
}

// The tangent and the curvature (dx/ds, d^2 x / ds^2) of the programmed move ending at point m, at its point `at`
// (m - 1 or m): along a straight move's direction with none; on an arc, perpendicular to the radius, heading the
// way the move goes, and -radial / r^2 (times the chord parameter's speed).
std::pair<Eigen::VectorXd, Eigen::VectorXd> move_direction(const GcodeRun& run, std::size_t m, std::size_t at) {
  const io::GcodePoint& end = run.points[m];
  const Eigen::Vector3d chord = end.position - run.points[m - 1].position;
  if (end.arc_normal_axis < 0) return {chord.normalized(), Eigen::Vector3d::Zero()};
  Eigen::Vector3d radial = run.points[at].position - end.arc_centre;
  radial[end.arc_normal_axis] = 0.0;
  Eigen::Vector3d tangent = Eigen::Vector3d::Unit(end.arc_normal_axis).cross(radial).normalized();
  if (tangent.dot(chord) < 0.0) tangent = -tangent;
  // The path's parameter is the chord length (joint_path's knots), along which the arc runs faster than unit speed
  // by arc / chord = theta r / (2 r sin(theta / 2)): the end derivatives carry that speed, or the spline would bend
  // away from the circle near the ends.
  const double r = end.arc_radius, theta = 2.0 * std::asin(std::min(1.0, chord.norm() / (2.0 * r)));
  const double speed = chord.norm() > 0.0 ? theta * r / chord.norm() : 1.0;
  return {speed * tangent, -speed * speed * radial / radial.squaredNorm()};
}

PathEnds ends_of(const GcodeRun& run, std::size_t first, std::size_t last) {
  const auto [t0, k0] = move_direction(run, first + 1, first);
  const auto [t1, k1] = move_direction(run, last, last);
  return {t0, k0, t1, k1};
}

// Splits [first, last] until one smooth curve through each part stays within `tolerance` of its moves, at the
// sharpest corner first (a safeguard: runs of one line or one arc pass it already).
void split_smooth(const GcodeRun& run, std::size_t first, std::size_t last, double tolerance,
                  std::vector<std::pair<std::size_t, std::size_t>>& runs) {
  if (last - first >= 2) {
    std::vector<Eigen::VectorXd> x;
    for (const Eigen::Vector3d& p : positions(run, first, last)) x.push_back(p);
    const PathEnds ends = ends_of(run, first, last);
    const PiecewisePolynomial curve = joint_path(x, &ends);
    double worst = 0.0;
    for (int k = 0; k < curve.num_segments(); ++k) {
      for (int j = 1; j < 16; ++j) {
        const double s = curve.breaks()[k] + (curve.breaks()[k + 1] - curve.breaks()[k]) * j / 16.0;
        worst = std::max(worst, distance_to_moves(curve.value(s), run, first, last));
      }
    }
    if (worst > tolerance) {
      std::size_t corner = first + 1;
      double sharpest = -1.0;
      for (std::size_t k = first + 1; k < last; ++k) {
        const Eigen::Vector3d in = run.points[k].position - run.points[k - 1].position;
        const Eigen::Vector3d out = run.points[k + 1].position - run.points[k].position;
        const double turn = std::atan2(in.cross(out).norm(), in.dot(out));
        if (turn > sharpest) sharpest = turn, corner = k;
      }
      split_smooth(run, first, corner, tolerance, runs);
      split_smooth(run, corner, last, tolerance, runs);
      return;
    }
  }
  runs.push_back({first, last});
}

// Whether the moves ending at points k and k + 1 form one curve the tool can follow without stopping at k:
// collinear straight moves, or chords of one arc, at one feed (a run's tool path need not break where the feed
// changes, so the feed of each s would be unknown: a G81's rapid to the R plane and its feed down are two runs).
bool same_curve(const GcodeRun& run, std::size_t k) {
  const io::GcodePoint &a = run.points[k], &b = run.points[k + 1];
  if (a.feed != b.feed) return false;
  if (a.arc_normal_axis >= 0 || b.arc_normal_axis >= 0) {
    return a.arc_normal_axis == b.arc_normal_axis && (a.arc_centre - b.arc_centre).norm() <= 1e-12 &&
           std::abs(a.arc_radius - b.arc_radius) <= 1e-12;
  }
  const Eigen::Vector3d in = a.position - run.points[k - 1].position, out = b.position - a.position;
  return in.cross(out).norm() <= 1e-9 * in.norm() * out.norm() && in.dot(out) > 0.0;
}

// One run's jerk-limited stage into the program's: the first run that did not converge is kept (else the last).
void accumulate(JerkStage& total, const JerkStage& run) {
  if (!run.ran) return;
  const bool failed_before = total.failed();
  const int iterations = total.solver.iterations + run.solver.iterations;
  const double seconds = total.solver.seconds + run.solver.seconds;
  if (!failed_before) total.solver = run.solver;
  total.solver.iterations = iterations;
  total.solver.seconds = seconds;
  total.ran = true;
  total.seed_duration += run.seed_duration;
}

}  // namespace

PathMinTime follow_program(const Problem& problem, const GcodeRun& run, const Robot* robot, int intervals,
                           std::ostream* report) {
  std::ostringstream discarded;
  std::ostream& out = report != nullptr ? *report : discarded;
  const Eigen::Matrix3d default_rotation = forward_kinematics(run.robot, problem.waypoints.front().q).linear();
  // Runs from rest to rest: the stops and orientation changes first, then the corners.
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t first = 0;
  for (std::size_t k = 1; k < run.points.size(); ++k) {
    const bool turns = k + 1 < run.points.size() &&
                       !orientation(run.points[k + 1], default_rotation)
                            .isApprox(orientation(run.points[k], default_rotation), 1e-12);
    if (k + 1 == run.points.size() || run.points[k].stop || turns || !same_curve(run, k)) {
      split_smooth(run, first, k, problem.gcode_arc_tolerance, runs);
      first = k;
    }
  }
  std::optional<PiecewisePolynomial> whole;
  int friction_passes = 0;
  JerkStage jerk_stage;
  double time_scale = 1.0;
  std::vector<double> arrival(run.points.size(), 0.0);  // when the tool reaches each point
  double worst = 0.0, fastest = 0.0;  // distance from the moves [m]; tool speed / feed of the nearest move
  std::size_t worst_point = 1, fastest_point = 1;
  Eigen::VectorXd seed = problem.waypoints.front().q;
  for (const auto& [from, to] : runs) {
    const Eigen::Matrix3d rotation = orientation(run.points[to], default_rotation);
    const PathEnds ends = ends_of(run, from, to);
    const CartesianPath path = cartesian_path(run.robot, positions(run, from, to), rotation,
                                              run.points[to].tool_length, seed, kIkSpacing, &ends);
    ParameterisationOptions options;
    options.grid_intervals = std::max(intervals, 1);
    options.robot = robot;
    options.speed_limit = [&, from = from](double s) {
      const std::size_t move = from + 1 + static_cast<std::size_t>(path.tool.segment_index(s));
      return run.points[move].feed / path.tool.derivative(s, 1).norm();  // feed / |dx/ds|: inf for G0
    };
    const TimeOptimalPath timed = parameterise_path(path.joints, problem.limits, options);
    friction_passes = std::max(friction_passes, timed.friction_passes);
    accumulate(jerk_stage, timed.jerk_stage);
    const double offset = whole ? whole->end_time() : 0.0;
    // Arrival at each point: the time the parameterisation reaches its knot (linear between grid times).
    for (std::size_t k = from == 0 ? 0 : from + 1; k <= to; ++k) {  // a run's first point: the previous run's end
      const double knot = path.tool.breaks()[k - from];
      const auto at = std::lower_bound(timed.s.begin(), timed.s.end(), knot - 1e-12);
      const std::size_t i = std::min<std::size_t>(at - timed.s.begin(), timed.s.size() - 1);
      arrival[k] = offset + timed.trajectory.breaks()[i];
    }
    // The tool against the programmed moves, at the problem's sample rate.
    const TrajectorySamples samples = timed.trajectory.sample(problem.sample_rate);
    for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
      const Eigen::VectorXd q = samples.derivative[0].row(k).transpose(), qd = samples.derivative[1].row(k).transpose();
      const Eigen::Isometry3d tool = forward_kinematics(run.robot, q);
      const Eigen::Vector3d tip = tool.translation() + run.points[to].tool_length * tool.linear().col(2);
      const double d = distance_to_moves(tip, run, from, to);
      // The move the sample is on, from the path position s(t).
      const double s = timed.timing.value(samples.t[k])[0];
      const std::size_t move = from + 1 + static_cast<std::size_t>(path.tool.segment_index(s));
      if (d > worst) worst = d, worst_point = move;
      const double ratio = (geometric_jacobian(run.robot, q).topRows<3>() * qd).norm() / run.points[move].feed;
      if (ratio > fastest) fastest = ratio, fastest_point = move;  // 0 for rapid moves (infinite feed)
    }
    time_scale = std::max(time_scale, timed.time_scale);
    out << "run " << run.program << ":" << run.points[from].line << "-" << run.points[to].line << " ("
        << to - from << " moves): " << std::setprecision(6) << timed.duration() << " s, slowed by "
        << timed.time_scale;
    if (timed.jerk_stage.ran) out << " (jerk-limited stage: " << describe(timed.jerk_stage) << ")";
    out << "\n";
    whole = whole ? whole->followed_by(timed.trajectory) : timed.trajectory;
    const double dwell = run.points[to].dwell;
    if (dwell > 0.0 && to + 1 < run.points.size()) {
      whole = whole->followed_by(PiecewisePolynomial::constant(whole->value(whole->end_time()), 0.0, dwell));
    }
    seed = whole->value(whole->end_time());
  }
  out << "largest distance of the tool from the programmed path: " << std::setprecision(4) << worst * 1e3
            << " mm (" << run.program << ":" << run.points[worst_point].line << ")\n"
            << "largest tool speed / feed rate at the samples: " << std::setprecision(7) << fastest << " ("
            << run.program << ":" << run.points[fastest_point].line << ")\n";
  print_events(run, arrival, out);
  return {*whole, friction_passes, jerk_stage, time_scale};
}

bool has_torque_limits(const Robot& robot) {
  return std::any_of(robot.links.begin(), robot.links.end(), [](const Link& l) { return std::isfinite(l.torque_limit); });
}

PathMinTime path_min_time(const Problem& problem, const std::optional<GcodeRun>& run, const Robot* robot,
                          int intervals, std::ostream* report) {
  if (run) return follow_program(problem, *run, robot, intervals, report);
  const TimeOptimalPath t = trajan::path_min_time(problem, robot, intervals);
  return {t.trajectory, t.friction_passes, t.jerk_stage, t.time_scale};
}

std::string describe(const JerkStage& stage) {
  std::ostringstream m;
  m << "Ipopt " << stage.solver.status << " (" << to_string(stage.solver.termination) << "), "
    << stage.solver.iterations << " iterations, " << std::setprecision(4) << 1e3 * stage.solver.seconds << " ms";
  return m.str();
}

}  // namespace trajan::cli
