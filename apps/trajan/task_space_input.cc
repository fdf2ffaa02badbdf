#include "task_space_input.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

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
  command->add_option("--gcode", inputs.gcode, "Waypoints from G-code (G0/G1 X Y Z [A B C] F), by IK of --robot");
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
  GcodeRun run{io::load_robot(in.robot), io::load_gcode(in.gcode)};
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

}  // namespace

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
