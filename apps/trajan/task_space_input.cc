#include "task_space_input.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/task_space.h"
#include "trajan/io/waypoint_csv.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/robot/kinematics.h"

namespace trajan::cli {

void add_waypoint_input_options(CLI::App* command, WaypointInputs& inputs) {
  command->add_option("--waypoints", inputs.waypoints_csv,
                      "Waypoints from a recording: CSV with q1..qn and optionally t (problem units)");
  command->add_option("--gcode", inputs.gcode,
                      "Waypoints from G-code (RS-274/NGC: G0 G1 G2 G3, cycles G81 G82, dwells), by IK of --robot");
  command->add_option("--robot", inputs.robot, "Robot file (YAML or .urdf) for --gcode");
  command->add_option("--tool-acceleration", inputs.tool_acceleration,
                      "With --gcode: limit on the tool point's acceleration [m/s^2] (default none)")
      ->check(CLI::PositiveNumber);
}

std::optional<GcodeRun> replace_waypoints(Problem& problem, const WaypointInputs& given) {
  if (!given.waypoints_csv.empty() && !given.gcode.empty()) throw InvalidInput("give --waypoints or --gcode, not both");
  const double scale = problem.units == "deg" ? M_PI / 180.0 : 1.0;
  if (!given.waypoints_csv.empty()) {
    problem.waypoints = io::waypoints_from_csv(io::load_csv(given.waypoints_csv, "the waypoint CSV", io::kMaxDescriptionBytes), scale);
    return std::nullopt;
  }
  if (given.gcode.empty() && problem.gcode_program.empty() && !given.robot.empty()) {
    throw InvalidInput("--robot is for --gcode (IK of the program's points)");
  }
  // The problem's own gcode: and robot: where the command line names none.
  WaypointInputs in = given;
  if (in.gcode.empty()) in.gcode = problem.gcode_program;
  if (in.gcode.empty()) return std::nullopt;
  if (in.robot.empty()) in.robot = problem.robot_file;
  if (in.robot.empty()) throw InvalidInput("--gcode needs --robot: the points are solved by its inverse kinematics");
  io::GcodeSettings settings{problem.gcode_work_offsets, problem.gcode_tool_lengths, problem.gcode_arc_tolerance};
  io::GcodeProgram program = io::load_gcode(in.gcode, settings);
  GcodeRun run{io::load_robot(in.robot), std::move(program.points), std::move(program.events), in.gcode};
  const int n = run.robot.num_joints();
  // The IK starts from the problem's first waypoint when it fits the robot (the arm's current posture), else zero;
  // the tool keeps that posture's orientation where the program gives no A B C.
  const Eigen::VectorXd seed = problem.waypoints.size() > 0 && problem.waypoints.front().q.size() == n
                                   ? problem.waypoints.front().q
                                   : Eigen::VectorXd::Zero(n);
  std::vector<std::string> names;
  for (const io::GcodePoint& p : run.points) names.push_back(in.gcode + ":" + std::to_string(p.line));
  const io::JointWaypoints joints = io::solve_poses(
      run.robot, io::gcode_poses(run.points, forward_kinematics(run.robot, seed).linear()), names, seed);
  if (joints.q.size() < 2) throw InvalidInput(in.gcode + ": one move only; a trajectory needs a start and a goal");
  if (problem.limits.num_joints() != n) {
    throw InvalidInput(in.gcode + ": the problem's limits are for " + std::to_string(problem.limits.num_joints()) +
                       " joints; robot " + run.robot.name + " has " + std::to_string(n));
  }
  problem.waypoints.clear();
  for (const Eigen::VectorXd& q : joints.q) problem.waypoints.push_back({q, std::nullopt, std::nullopt, std::nullopt});
  double worst_position = 0.0, worst_orientation = 0.0;
  for (const IkSummary& s : joints.ik) {
    worst_position = std::max(worst_position, s.position_error);
    worst_orientation = std::max(worst_orientation, s.orientation_error);
  }
  std::cout << "G-code " << in.gcode << ": " << run.points.size() << " points solved by IK of " << run.robot.name
            << ", worst residual " << worst_position << " m, " << worst_orientation << " rad\n";
  if (run.points.size() <= 50) {
    std::cout << std::left << std::setw(8) << "point" << std::setw(8) << "line" << std::right << std::setw(16)
              << "position [m]" << std::setw(16) << "rotation [rad]" << std::setw(16) << "manipulability\n";
    for (std::size_t k = 0; k < run.points.size(); ++k) {
      const IkSummary& s = joints.ik[k];
      std::cout << std::left << std::setw(8) << k << std::setw(8) << run.points[k].line << std::right
                << std::setprecision(3) << std::setw(16) << s.position_error << std::setw(16) << s.orientation_error
                << std::setw(15) << std::setprecision(4) << s.manipulability << "\n";
    }
  }
  return run;
}

namespace {

// The times at which the trajectory passes the G-code points, and the tool's peaks over each move.
std::vector<io::ToolPeaks> tool_peaks(const PiecewisePolynomial& trajectory, const Problem& problem,
                                      const GcodeRun& run) {
  const optimise::WaypointStates along = optimise::states_along(trajectory, problem);
  std::vector<double> times{trajectory.start_time()};
  for (double d : along.durations) times.push_back(times.back() + d);
  return io::peak_tool_motion(run.robot, trajectory, times, problem.sample_rate);
}

// Per move, the time scaling that brings it within its feed and the tool acceleration limit (1: within already).
// Time scaling by f divides speeds by f and accelerations by f^2.
std::vector<double> move_ratios(const std::vector<io::ToolPeaks>& peaks, const GcodeRun& run, double tool_acceleration) {
  std::vector<double> ratios;
  for (std::size_t k = 0; k < peaks.size(); ++k) {
    double r = 1.0;
    const double feed = run.points[k + 1].feed;
    if (std::isfinite(feed)) r = std::max(r, peaks[k].speed / feed);
    if (tool_acceleration > 0.0) r = std::max(r, std::sqrt(peaks[k].acceleration / tool_acceleration));
    ratios.push_back(r);
  }
  return ratios;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double u = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

}  // namespace

double distance_to_move(const Eigen::Vector3d& p, const GcodeRun& run, std::size_t m) {
  const io::GcodePoint& end = run.points[m];
  const Eigen::Vector3d& a = run.points[m - 1].position;
  if (end.arc_normal_axis < 0) return distance_to_segment(p, a, end.position);
  const int n = end.arc_normal_axis;
  Eigen::Vector3d radial = p - end.arc_centre;
  radial[n] = 0.0;
  const Eigen::Vector3d ab = end.position - a;
  const double length2 = ab.squaredNorm();
  const double u = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(radial.norm() - end.arc_radius, p[n] - (a[n] + u * ab[n]));
}

namespace {

// The largest distance of the tool tip from the programmed path (its moves as straight segments; the arcs' chords
// are within the arc tolerance of their circles), at the sample rate: each sample against the move it belongs to by
// time and its neighbours.
void report_path_deviation(const PiecewisePolynomial& trajectory, const GcodeRun& run,
                           const std::vector<double>& arrival, double rate) {
  double worst = 0.0;
  std::size_t worst_move = 1;
  const int samples = static_cast<int>(std::clamp(std::ceil(trajectory.duration() * rate), 2.0, 1e7));
  std::size_t move = 1;  // the move [point move - 1, point move] the sample's time lies in
  for (int k = 0; k <= samples; ++k) {
    const double t = trajectory.start_time() + trajectory.duration() * k / samples;
    while (move + 1 < arrival.size() && t > arrival[move]) ++move;
    const Eigen::Isometry3d tool = forward_kinematics(run.robot, trajectory.value(t));
    const double length = run.points[move].tool_length;
    const Eigen::Vector3d tip = tool.translation() + length * tool.linear().col(2);
    double distance = INFINITY;
    for (std::size_t m = std::max<std::size_t>(move, 2) - 1; m <= std::min(move + 1, run.points.size() - 1); ++m) {
      distance = std::min(distance, distance_to_move(tip, run, m));
    }
    if (distance > worst) worst = distance, worst_move = move;
  }
  std::cout << "largest distance of the tool from the programmed path: " << std::setprecision(4) << worst * 1e3
            << " mm (move " << worst_move << ", " << run.program << ":" << run.points[worst_move].line << ")\n";
}

}  // namespace

bool GcodeRun::stops() const {
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    if (points[k].stop) return true;
  }
  return false;
}

PiecewisePolynomial through_program(const Problem& problem, const GcodeRun& run,
                                    const std::function<PiecewisePolynomial(const Problem&, const GcodeRun&)>& make) {
  std::optional<PiecewisePolynomial> whole;
  std::vector<double> arrival;  // when the trajectory reaches each point
  std::size_t first = 0;
  for (std::size_t k = 1; k < run.points.size(); ++k) {
    if (!run.points[k].stop && k + 1 < run.points.size()) continue;
    Problem part = problem;
    part.waypoints.assign(problem.waypoints.begin() + static_cast<long>(first),
                          problem.waypoints.begin() + static_cast<long>(k) + 1);
    GcodeRun part_run = run;
    part_run.points.assign(run.points.begin() + static_cast<long>(first), run.points.begin() + static_cast<long>(k) + 1);
    const PiecewisePolynomial t = make(part, part_run);
    const double offset = whole ? whole->end_time() : t.start_time();
    const optimise::WaypointStates along = optimise::states_along(t, part);
    double at = offset;
    if (arrival.empty()) arrival.push_back(at);
    for (double d : along.durations) arrival.push_back(at += d);
    whole = whole ? whole->followed_by(t) : t;
    const double dwell = run.points[k].dwell;
    if (dwell > 0.0 && k + 1 < run.points.size()) {
      whole = whole->followed_by(PiecewisePolynomial::constant(problem.waypoints[k].q, 0.0, dwell));
    }
    if (k + 1 < run.points.size()) {
      std::cout << "stop at point " << k << " (" << run.program << ":" << run.points[k].line << ") for " << dwell
                << " s\n";
    }
    first = k;
  }
  report_path_deviation(*whole, run, arrival, problem.sample_rate);
  print_events(run, arrival, std::cout);
  return *whole;
}

void print_events(const GcodeRun& run, const std::vector<double>& arrival, std::ostream& out) {
  if (run.events.empty()) return;
  out << "events (" << run.program << "):\n";
  for (const io::GcodeEvent& e : run.events) {
    const double t = e.points_before == 0 ? arrival.front() : arrival[e.points_before - 1];
    out << "  line " << std::setw(5) << e.line << "  t = " << std::setw(10) << std::setprecision(6) << t << " s  "
        << e.what << "\n";
  }
}

std::vector<double> task_space_ratios(const PiecewisePolynomial& trajectory, const Problem& problem,
                                      const GcodeRun& run, double tool_acceleration) {
  return move_ratios(tool_peaks(trajectory, problem, run), run, tool_acceleration);
}

void constrain_via_tool_speeds(Problem& problem, const GcodeRun& run) {
  for (std::size_t w = 1; w + 1 < problem.waypoints.size(); ++w) {
    const double limit = std::min(run.points[w].feed, run.points[w + 1].feed);  // the moves ending and starting here
    if (!std::isfinite(limit)) continue;
    problem.optimise.via_speed_limits.push_back(
        {static_cast<int>(w), geometric_jacobian(run.robot, problem.waypoints[w].q).topRows(3), limit});
  }
}

PiecewisePolynomial keep_feed_rates(const PiecewisePolynomial& trajectory, const Problem& problem, const GcodeRun& run,
                                    double tool_acceleration) {
  const std::vector<io::ToolPeaks> peaks = tool_peaks(trajectory, problem, run);
  const std::vector<double> ratios = move_ratios(peaks, run, tool_acceleration);
  const double factor = *std::max_element(ratios.begin(), ratios.end());
  std::cout << std::setprecision(6) << std::left << std::setw(8) << "move" << std::setw(8) << "line" << std::right << std::setw(14)
            << "feed [m/s]" << std::setw(18) << "peak tool [m/s]" << std::setw(20) << "peak tool [m/s^2]" << "\n";
  for (std::size_t k = 0; k < peaks.size(); ++k) {
    const double feed = run.points[k + 1].feed;
    std::cout << std::left << std::setw(8) << k + 1 << std::setw(8) << run.points[k + 1].line << std::right
              << std::setw(14) << (std::isfinite(feed) ? std::to_string(feed) : std::string("rapid"))
              << std::setw(18) << peaks[k].speed / factor << std::setw(20) << peaks[k].acceleration / (factor * factor)
              << "\n";
  }
  if (factor > 1.0) {
    std::cout << "time-scaled by " << std::setprecision(6) << factor
              << " so that every move keeps its feed rate" << (tool_acceleration > 0.0 ? " and the tool acceleration limit" : "")
              << " (joint peaks fall with it)\n";
    return trajectory.time_scaled(factor);
  }
  return trajectory;
}

}  // namespace trajan::cli
