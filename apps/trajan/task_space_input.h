#pragma once

// The task-space and teach-pendant inputs of generate and optimise (issue 7): --waypoints joints.csv replaces the
// problem's waypoints by a recording; --gcode prog.nc --robot R by the inverse kinematics of the program's points,
// and the result is slowed, if need be, until every G1 move keeps its feed rate.

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/io/gcode.h"
#include "trajan/profiles/problem.h"
#include "trajan/robot/robot_model.h"

namespace trajan::cli {

struct WaypointInputs {
  std::string waypoints_csv, gcode, robot;
  double tool_acceleration = 0.0;  // [m/s^2] --tool-acceleration: limit on the tool point's acceleration; 0 = none
};

void add_waypoint_input_options(CLI::App* command, WaypointInputs& inputs);

struct GcodeRun {
  Robot robot;
  std::vector<io::GcodePoint> points;
  std::vector<io::GcodeEvent> events;
  std::string program;  // the file, for messages
  bool stops() const;   // the tool comes to rest at some point before the last (G4, M0, M1, G82)
};

// Replaces the problem's waypoints as the inputs say (nothing when none is given). Throws InvalidInput naming the
// file, line or via point.
std::optional<GcodeRun> replace_waypoints(Problem& problem, const WaypointInputs& inputs);

// The distance from p to the programmed move ending at point m: its segment, or for an arc's chord the arc itself
// (the radial error in the arc's plane and the error along its normal against the chord, for helices).
double distance_to_move(const Eigen::Vector3d& p, const GcodeRun& run, std::size_t m);

// A trajectory through the program's points made run by run: the stops (G4 dwell, M0, M1, G82) split the program
// into runs from rest to rest, `make` builds each run's trajectory from its problem (the run's waypoints) and run,
// and the runs are joined with holds of the dwells. Without stops, make(problem, run). Prints the program's events
// with their lines and the times the trajectory reaches them.
PiecewisePolynomial through_program(const Problem& problem, const GcodeRun& run,
                                    const std::function<PiecewisePolynomial(const Problem&, const GcodeRun&)>& make);

// The program's events with their lines and the times the trajectory reaches them (arrival: per point).
void print_events(const GcodeRun& run, const std::vector<double>& arrival, std::ostream& out);

// Per G-code move, the factor by which its duration must grow to keep its feed and the tool acceleration limit
// (1 where it does already).
std::vector<double> task_space_ratios(const PiecewisePolynomial& trajectory, const Problem& problem,
                                      const GcodeRun& run, double tool_acceleration);

// The feed rates as min-time constraints: the tool speed at every via point within the feeds of the G1 moves that
// meet there (the problem's waypoints must be the program's points).
void constrain_via_tool_speeds(Problem& problem, const GcodeRun& run);

// The trajectory time-scaled (slower, by the smallest factor) so that every G1 move's peak tool-point speed is within
// its feed and, with a tool acceleration limit, every move's peak tool acceleration within it; the per-move table is
// printed on stdout.
PiecewisePolynomial keep_feed_rates(const PiecewisePolynomial& trajectory, const Problem& problem, const GcodeRun& run,
                                    double tool_acceleration);

}  // namespace trajan::cli
