#pragma once

// The joint-space problem every generator reads (DESIGN.md, "Problem YAML"), in SI units: the YAML reader converts
// degrees to radians before anything else sees the numbers.

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "trajan/core/joint_limits.h"

namespace trajan {

struct Waypoint {
  Eigen::VectorXd q;                   // [rad | m]
  std::optional<Eigen::VectorXd> qd;   // start/goal default 0; via points free unless given
  std::optional<Eigen::VectorXd> qdd;  // start/goal default 0; via points free unless given
  std::optional<double> t;             // [s] absolute time; the first waypoint's defaults to 0
};

// The problem's `optimise:` section (issue 3): what `trajan optimise` minimises and how.
struct OptimiseSpec {
  std::string objective = "min-time";  // min-time | min-jerk | time-jerk
  std::optional<double> duration;      // [s] total time; required by min-jerk, which shares it among the segments
  double weight_time = 1.0;            // time-jerk: w_t T + w_j sum_i integral (qddd_i / jmax_i)^2 dt
  double weight_jerk = 0.01;
  std::string seed = "double-s-stop";  // the analytic generator (profile name) whose trajectory starts the NLP
  std::string solver = "ipopt";   // ipopt | nlopt | nlopt:slsqp | nlopt:mma | nlopt:ccsaq
  // Task-space limits for min-time (trajan optimise --gcode sets them, from the robot's Jacobian at the via points):
  // the tool-point speed |J_w qd_w| <= limit at via point w, and lower bounds on the segment durations [s].
  struct ViaSpeedLimit {
    int waypoint = 0;
    Eigen::MatrixXd jacobian;  // 3 x joints: the tool point's linear-velocity Jacobian there
    double limit = 0.0;        // [m/s]
  };
  std::vector<ViaSpeedLimit> via_speed_limits;
  std::vector<double> min_segment_durations;
};

struct Problem {
  std::string name;
  std::string units = "rad";  // what the file was written in (rad | deg); every number here is already SI
  JointLimits limits;
  std::vector<Waypoint> waypoints;  // first = start, last = goal, others = via points
  std::string profile = "double-s";
  double sample_rate = 1000.0;                        // [Hz]
  std::optional<Eigen::VectorXd> blend_acceleration;  // LFPB's |qdd_b| per joint; default: the acceleration limit
  std::optional<double> blend_duration;               // lfpb, linear-quintic: every blend's duration instead [s]
  std::optional<double> blend_radius;                 // linear-circular: the arc radius at every via point
  std::optional<double> blend_deviation;              // linear-circular: the largest distance from a via point
  OptimiseSpec optimise;                              // read by `trajan optimise` only
  // The files the problem names, resolved against its own folder (empty: none). `gcode:` is a G-code program whose
  // points, by the inverse kinematics of `robot:`, replace the waypoints (generate, optimise); `robot:` is also the
  // simulated plant (io/simulation_setup.h).
  std::string gcode_program, robot_file;
  // The G-code program's settings (io/gcode.h; problem YAML work_offsets:, tools:, arc_tolerance:, in mm there):
  // G54-G59 work offsets and tool lengths by H number [m], and the arcs' chord tolerance [m].
  std::map<int, Eigen::Vector3d> gcode_work_offsets;
  std::map<int, double> gcode_tool_lengths;
  double gcode_arc_tolerance = 1e-5;

  int num_joints() const { return waypoints.empty() ? 0 : static_cast<int>(waypoints.front().q.size()); }
  // True when every waypoint after the first has a time (false when none has; mixed input is rejected on load).
  bool has_times() const { return waypoints.size() > 1 && waypoints.back().t.has_value(); }
  Eigen::VectorXd start_velocity() const;
  Eigen::VectorXd goal_velocity() const;
  Eigen::VectorXd start_acceleration() const;
  Eigen::VectorXd goal_acceleration() const;
  // Waypoint times t_0 .. t_n (requires has_times(); t_0 defaults to 0).
  std::vector<double> times() const;
  // Waypoint positions as rows of a (waypoints x joints) matrix.
  Eigen::MatrixXd positions() const;
  // Throws InvalidInput naming the waypoint, field, joint and value on any inconsistency: lengths, NaN, times not
  // increasing, mixed timed and untimed waypoints, non-positive limits.
  void validate() const;
};

}  // namespace trajan
