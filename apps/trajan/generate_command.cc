#include "generate_command.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <sstream>

#include "exit_codes.h"
#include "joint_report.h"
#include "task_space_input.h"
#include "trajan/core/error.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/io/atomic_file.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/io/summary_csv.h"
#include "trajan/io/trajectory_csv.h"
#include "trajan/io/pose_generation.h"
#include "trajan/profiles/linear_circular.h"
#include "trajan/profiles/linear_circular_summary.h"
#include "trajan/profiles/profile_registry.h"

namespace trajan::cli {
namespace {

struct GenerateOptions {
  std::string problem;
  std::string profile;  // empty: the problem's own
  std::string output;   // trajectory CSV; empty: none
  std::string summary;  // summary CSV; empty: none
  double rate = 0.0;    // [Hz]; 0: the problem's sample_rate
  std::vector<double> velocity, acceleration, jerk;  // limit overrides in the problem's units
  bool list_profiles = false;
  WaypointInputs inputs;  // --waypoints, --gcode, --robot
};

// One number for every joint, or one per joint, in the problem's units.
Eigen::VectorXd override_limit(const std::vector<double>& values, int joints, double scale, const char* flag) {
  if (values.size() != 1 && static_cast<int>(values.size()) != joints) {
    std::ostringstream m;
    m << "--" << flag << " has " << values.size() << " values; give one, or one per joint (" << joints << ")";
    throw InvalidInput(m.str());
  }
  Eigen::VectorXd v(joints);
  for (int i = 0; i < joints; ++i) v[i] = scale * values[values.size() == 1 ? 0 : i];
  return v;
}

void list_profiles() {
  const auto line = [](const std::string& name, const std::string& description) {
    std::cout << std::left << std::setw(22) << name << description << "\n";
  };
  for (const ProfileInfo& p : joint_profiles()) line(p.name, p.description);
  line("linear-circular", "task space R^n (the joints are the axes): lines joined by circular arcs (blend: {radius} or "
                          "{deviation}), speed profile under the velocity and acceleration limits");
  for (const io::PoseProfileInfo& p : io::pose_profiles()) line(p.name, p.description);
}

// A sampled trajectory that breaks its profile's promises is a bug in trajan: an error, never a file.
void verify_sampled(const TrajectorySamples& samples, const Problem& problem, const std::string& profile) {
  const auto bug = [&](const std::string& what) {
    throw std::logic_error("profile " + profile + " produced a trajectory that " + what + " (a bug in trajan)");
  };
  for (int order = 0; order <= 2; ++order) {  // positions to accelerations (the jerk steps where arcs begin)
    if (!samples.derivative[static_cast<std::size_t>(order)].allFinite()) bug("is not finite");
  }
  const Eigen::Index last = samples.t.size() - 1;
  if ((samples.derivative[0].row(0).transpose() - problem.waypoints.front().q).norm() > 1e-9 ||
      (samples.derivative[0].row(last).transpose() - problem.waypoints.back().q).norm() > 1e-9) {
    bug("misses the start or the goal");
  }
  for (int i = 0; i < samples.derivative[1].cols(); ++i) {
    if (samples.derivative[1].col(i).cwiseAbs().maxCoeff() > problem.limits.velocity[i] * (1 + 1e-9) ||
        samples.derivative[2].col(i).cwiseAbs().maxCoeff() > problem.limits.acceleration[i] * (1 + 1e-9)) {
      bug("exceeds a limit of axis " + std::to_string(i + 1));
    }
  }
}

// Linear with circular blends: a task-space path sampled at the rate, summarised from exact extrema of its lines
// and arcs (profiles/linear_circular_summary.h).
int generate_linear_circular(Problem problem, const GenerateOptions& o, io::AtomicOutputs& outputs) {
  const LinearCircularTrajectory trajectory = linear_circular(problem);
  const TrajectorySamples samples = trajectory.sample(problem.sample_rate);
  verify_sampled(samples, problem, "linear-circular");
  const TrajectorySummary summary = summarise(trajectory, problem.limits);
  if (!o.output.empty()) outputs.add(o.output, io::trajectory_csv(samples));
  if (!o.summary.empty()) outputs.add(o.summary, io::summary_csv({{problem.profile, summary}}));
  outputs.commit();
  double largest_deviation = 0.0, smallest_radius = std::numeric_limits<double>::infinity();
  int arcs = 0;
  for (const PathPiece& p : trajectory.path().pieces()) {
    if (!p.is_arc) continue;
    ++arcs;
    smallest_radius = std::min(smallest_radius, p.radius);
    largest_deviation = std::max(largest_deviation, trajectory.path().deviation(p.via_point));
  }
  print_joint_summary(problem, summary, static_cast<std::size_t>(samples.t.size()), true);
  std::cout << "path length " << std::setprecision(6) << trajectory.path().length() << ", " << arcs << " arcs";
  if (arcs > 0) std::cout << " (smallest radius " << smallest_radius << ", via points passed within " << largest_deviation << ")";
  std::cout << "\njerk is not bounded: the curvature steps where a line meets an arc\n";
  return kSuccess;
}

int generate_joint(Problem problem, const GenerateOptions& o, io::AtomicOutputs& outputs) {
  const double scale = problem.units == "deg" ? M_PI / 180.0 : 1.0;
  const int joints = problem.num_joints();
  if (!o.velocity.empty()) problem.limits.velocity = override_limit(o.velocity, joints, scale, "velocity-limit");
  if (!o.acceleration.empty()) {
    problem.limits.acceleration = override_limit(o.acceleration, joints, scale, "acceleration-limit");
  }
  if (!o.jerk.empty()) problem.limits.jerk = override_limit(o.jerk, joints, scale, "jerk-limit");
  if (!o.profile.empty()) problem.profile = o.profile;
  if (o.rate > 0.0) problem.sample_rate = o.rate;
  const std::optional<GcodeRun> gcode = replace_waypoints(problem, o.inputs);
  // Blend settings only some profiles read: given for the profile asked for here, they would be silently dropped.
  // (compare and optimise run other profiles on the same problem, whose blend settings are for its own profile.)
  const bool blended = problem.profile == "lfpb" || problem.profile == "linear-quintic";
  if ((problem.blend_radius || problem.blend_deviation) && problem.profile != "linear-circular") {
    throw InvalidInput("blend.radius and blend.deviation apply to profile linear-circular only, not " + problem.profile);
  }
  if ((problem.blend_duration || problem.blend_acceleration) && !blended) {
    throw InvalidInput(std::string(problem.blend_duration ? "blend.duration" : "blend_acceleration") +
                       " applies to profiles lfpb and linear-quintic only, not " + problem.profile);
  }
  if (problem.profile == "linear-circular") {
    if (gcode) throw InvalidInput("linear-circular takes the waypoints of the problem, not a G-code program");
    return generate_linear_circular(problem, o, outputs);
  }

  const PiecewisePolynomial trajectory =
      gcode ? through_program(problem, *gcode,
                              [&](const Problem& part, const GcodeRun& run) {
                                return keep_feed_rates(generate(part), part, run, o.inputs.tool_acceleration);
                              })
            : generate(problem);
  const TrajectorySummary summary =
      summarise(trajectory, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
  const TrajectorySamples samples = trajectory.sample(problem.sample_rate);
  if (!o.output.empty()) outputs.add(o.output, io::trajectory_csv(samples));
  if (!o.summary.empty()) outputs.add(o.summary, io::summary_csv({{problem.profile, summary}}));
  outputs.commit();
  print_joint_summary(problem, summary, static_cast<std::size_t>(samples.t.size()));
  return kSuccess;
}

// A pose problem (io/pose_generation.h): the samples, the position's summary row (not for se3-screw, whose positions
// are not polynomials), and the peaks.
int generate_poses(io::PoseProblem problem, const GenerateOptions& o, io::AtomicOutputs& outputs) {
  if (!o.profile.empty()) problem.profile = o.profile;
  if (o.rate > 0.0) problem.sample_rate = o.rate;
  io::check_pose_profile(problem.profile, "profile ");
  if (!o.velocity.empty() || !o.acceleration.empty() || !o.jerk.empty()) {
    throw InvalidInput("joint limit overrides do not apply to a pose problem");
  }
  if (!o.summary.empty() && problem.profile == "se3-screw") {
    throw InvalidInput("--summary reports exact extrema of polynomial positions; se3-screw has none "
                       "(use se3-cubic or se3-quintic for a summary row)");
  }
  const io::GeneratedPoses g = io::generate_poses(problem);
  const PoseSamples& samples = g.samples;
  if (!g.orientation.empty()) std::cout << "orientation: " << g.orientation << "\n";
  if (!o.output.empty()) outputs.add(o.output, io::pose_csv(samples));
  if (!o.summary.empty()) outputs.add(o.summary, io::summary_csv({{problem.profile, *g.position_summary}}));
  outputs.commit();
  double omega = 0.0, alpha = 0.0;
  for (int n = 0; n < samples.t.size(); ++n) {
    omega = std::max(omega, samples.body_velocity.row(n).norm());
    alpha = std::max(alpha, samples.body_acceleration.row(n).norm());
  }
  std::cout << "problem " << (problem.name.empty() ? "(unnamed)" : problem.name) << ", profile " << problem.profile
            << ", " << problem.times.size() << " poses\n"
            << "duration " << std::setprecision(9) << samples.t[samples.t.size() - 1] - samples.t[0] << " s, "
            << samples.t.size() << " samples at " << problem.sample_rate << " Hz\n"
            << std::setprecision(6);
  if (g.position_summary) {
    std::cout << "peak |v| per axis x, y, z [m/s]: " << g.position_summary->peak_velocity.transpose()
              << "\npeak |a| per axis x, y, z [m/s^2]: " << g.position_summary->peak_acceleration.transpose() << "\n";
  } else {
    std::cout << "peak tool speed " << *g.sampled_peak_speed << " m/s (over the samples)\n";
  }
  std::cout << "peak |omega| " << omega << " rad/s, peak |alpha| " << alpha << " rad/s^2 (over the samples)\n";
  return kSuccess;
}

}  // namespace

void add_generate_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate a trajectory from a problem file with an analytic profile");
  cmd->add_option("problem", options->problem, "Problem YAML (DESIGN.md: waypoints, limits, profile)");
  cmd->add_option("--profile", options->profile, "Profile, overriding the problem's (see --list-profiles)");
  cmd->add_option("-o,--output", options->output, "Trajectory CSV to write (t, q, qd, qdd, qddd); none by default");
  cmd->add_option("-s,--summary", options->summary, "Summary CSV to write (one report row); none by default");
  cmd->add_option("--rate", options->rate, "Sample rate in Hz, overriding the problem's sample_rate (default 1000)")
      ->check(CLI::Range(1e-6, 1e6));
  cmd->add_option("--velocity-limit", options->velocity, "Velocity limit(s), one or one per joint, problem units")
      ->delimiter(',');
  cmd->add_option("--acceleration-limit", options->acceleration, "Acceleration limit(s), problem units")
      ->delimiter(',');
  cmd->add_option("--jerk-limit", options->jerk, "Jerk limit(s), problem units")->delimiter(',');
  cmd->add_flag("--list-profiles", options->list_profiles, "List the profiles and exit");
  add_waypoint_input_options(cmd, options->inputs);
  cmd->callback([options, &exit_code] {
    exit_code = run_reporting_errors([&] {
      if (options->list_profiles) {
        list_profiles();
        return static_cast<int>(kSuccess);
      }
      if (options->problem.empty()) throw InvalidInput("generate needs a problem file (trajan generate --help)");
      io::AtomicOutputs outputs;
      const io::ProblemFile file = io::load_problem(options->problem);
      if (const auto* joint = std::get_if<Problem>(&file)) {
        return naming_file(options->problem, [&] { return generate_joint(*joint, *options, outputs); });
      }
      return naming_file(options->problem,
                         [&] { return generate_poses(std::get<io::PoseProblem>(file), *options, outputs); });
    });
  });
}

}  // namespace trajan::cli
