#include "optimise_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "exit_codes.h"
#include "joint_report.h"
#include "program_following.h"
#include "task_space_input.h"
#include "trajan/core/error.h"
#include "trajan/core/trajectory_summary.h"
#include "trajan/io/atomic_file.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/io/summary_csv.h"
#include "trajan/io/trajectory_csv.h"
#include "trajan/optimise/active_limits.h"
#include "trajan/optimise/grid_bound.h"
#include "trajan/optimise/optimiser.h"
#include "trajan/optimise/smooth_transcription.h"
#include "trajan/optimise/waypoint_states.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/io/robot_file.h"
#include "trajan/path/joint_path.h"
#include "trajan/path/time_optimal_parameterisation.h"

namespace trajan::cli {
namespace {

struct OptimiseOptions {
  std::string problem;
  std::string objective, solver, seed;  // empty: the problem's optimise section (or its defaults)
  double duration = 0.0;                // [s]; 0: the problem's
  std::vector<double> weights;          // --weights time,jerk
  std::vector<double> sweep;            // time-jerk: jerk weights to sweep
  std::string output, summary;
  double rate = 0.0;
  bool quiet = false;
  bool verify = false;     // min-time: compute the grid bound and the gap
  int grid_steps = optimise::kDefaultGridSteps;
  int path_intervals = 1000;  // path-min-time: grid intervals along the path
  WaypointInputs inputs;  // --waypoints, --gcode, --robot
};

// "objective 4.9072 (seed 5.6073, 12.49 % lower)" in the objective's own unit.
std::string improvement(const optimise::OptimisationResult& r, const std::string& objective) {
  std::ostringstream s;
  const char* unit = objective == "min-time" ? " s" : "";
  s << std::setprecision(9) << r.solver.objective << unit << " (seed " << r.seed_profile << ": " << r.seed_objective
    << unit;
  if (r.seed_objective > 0.0) {
    const double change = 100.0 * (r.solver.objective - r.seed_objective) / r.seed_objective;
    s << ", " << std::setprecision(4) << std::abs(change) << (change <= 0.0 ? " % lower" : " % higher");
  }
  s << ")";
  return s.str();
}

void print_solver_summary(const Problem& p, const optimise::OptimisationResult& r) {
  std::cout << "optimise " << p.optimise.objective << " with "
            << r.solved_by << ": " << r.solver.status
            << " ("
            << to_string(r.solver.termination) << "), " << r.solver.iterations << " iterations, "
            << std::setprecision(4) << 1e3 * r.solver.seconds << " ms";
  if (r.refinements > 0) std::cout << ", " << r.refinements << " limit refinements";
  std::cout << "\nobjective " << improvement(r, p.optimise.objective) << ", max constraint violation "
            << std::setprecision(3) << r.solver.max_violation << "\n";
  if (r.start_duration) {
    std::cout << "exact search over the via states: " << std::setprecision(9) << r.trajectory.duration() << " s from "
              << *r.start_duration << " s at " << r.start << "'s via states (" << r.search_evaluations
              << " evaluations, " << std::setprecision(4) << 1e3 * r.search_seconds << " ms)\n";
    if (!r.edge_restart.empty()) {
      std::cout << "  it ended on a blocked interval's edge and searched again from " << r.edge_restart << "\n";
    }
  }
}

// Per segment: its duration, the slowest joint, and the limits each joint reaches (v, a, j; '.' where not).
void print_structure(const Problem& p, const PiecewisePolynomial& t) {
  std::cout << "structure: per segment the slowest joint and the limits each joint reaches (v a j)\n"
            << std::left << std::setw(9) << "segment" << std::setw(14) << "duration [s]" << std::setw(9) << "slowest";
  for (int i = 0; i < p.num_joints(); ++i) std::cout << std::setw(8) << ("joint " + std::to_string(i + 1));
  std::cout << "\n";
  const std::vector<optimise::SegmentLimits> segments = optimise::active_limits(t, p);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const optimise::SegmentLimits& s = segments[k];
    std::ostringstream duration;
    duration << std::setprecision(6) << s.duration;
    std::cout << std::setw(9) << k << std::setw(14) << duration.str() << std::setw(9) << s.slowest_joint + 1;
    for (const std::array<bool, 3>& reached : s.reached) {
      std::string flags;
      for (int q = 0; q < 3; ++q) {
        flags += std::string(q ? " " : "") + (reached[static_cast<std::size_t>(q)] ? "vaj"[q] : '.');
      }
      std::cout << std::setw(8) << flags;
    }
    std::cout << "\n";
  }
  std::cout << std::right;
}

// The grid bound (grid_bound.h) from the stopping seed and from the optimum, the smaller kept, and the gap.
optimise::GridBound print_bound(const Problem& p, const PiecewisePolynomial& optimum, int steps,
                                const optimise::NlpOptions& options) {
  optimise::NlpOptions quiet = options;
  quiet.on_iteration = nullptr;
  const optimise::GridBound from_seed = optimise::grid_bound(p, steps, quiet);
  const optimise::GridBound from_optimum = optimise::grid_bound(p, steps, quiet, optimum);
  for (const optimise::GridBound* b : {&from_seed, &from_optimum}) {
    if (!b->feasible) std::cout << "grid bound not usable: " << b->infeasibility << "\n";
  }
  const optimise::GridBound& bound = optimise::better_bound(from_seed, from_optimum);
  if (!bound.feasible) return bound;
  const double gap = 100.0 * (optimum.duration() - bound.duration) / bound.duration;
  std::cout << "grid bound, " << steps << " constant-jerk steps per segment: " << std::setprecision(9)
            << from_seed.duration << " s from the stopping seed, " << from_optimum.duration
            << " s from the optimum\noptimum " << optimum.duration() << " s is " << std::setprecision(3)
            << std::abs(gap) << (gap <= 0.0 ? " % below" : " % above") << " the bound";
  if (gap > 1e-4) std::cout << ": a shorter trajectory exists (the search ended in a local minimum)";
  std::cout << "\n";
  const std::vector<double>& segments = bound.states.durations;
  const int resolving = optimise::ramp_resolving_steps(p, *std::max_element(segments.begin(), segments.end()));
  if (steps < resolving) {
    std::cout << "the grid's steps are longer than the shortest jerk ramp (A/J of a joint), so the bound may lie "
                 "well above the minimum; --grid-steps "
              << resolving << " resolves the ramps (and takes longer)\n";
  }
  return bound;
}

// Where the bound lies below the via-state search's result, the search again from the bound's via states (their
// exact total is at most the bound wherever the exact motions realise its segment durations): the result is it
// where it ends shorter. Where the exact motions cannot realise the bound's durations (README, Known limits) it stays
// above the bound, and the line printed says so.
void search_from_bound(const Problem& p, const optimise::GridBound& bound, int steps,
                       const optimise::NlpOptions& options, optimise::OptimisationResult& r) {
  const double before = r.trajectory.duration();
  const std::string name = "the " + std::to_string(steps) + "-step grid bound";
  const bool shorter = optimise::search_min_time_from(p, bound.states, name, options, r);
  std::cout << "exact search from " << name << "'s via states: " << std::setprecision(9) << r.trajectory.duration()
            << " s";
  if (shorter) {
    const double gap = 100.0 * (r.trajectory.duration() - bound.duration) / bound.duration;
    std::cout << " (was " << before << " s), " << std::setprecision(3) << std::abs(gap)
              << (gap <= 0.0 ? " % below" : " % above") << " the bound: the result\n";
  } else {
    std::cout << ", not shorter: the result stays the optimum's\n";
  }
}

optimise::NlpOptions nlp_options(const Problem& p, bool quiet) {
  optimise::NlpOptions o = optimise::solver_options(p.optimise.solver);
  if (!quiet) {
    o.on_iteration = [](int iteration, double objective, double violation) {
      std::fprintf(stderr, "iteration %4d  objective %.10g  violation %.3g\n", iteration, objective, violation);
    };
  }
  return o;
}

int report_failure(const optimise::OptimisationResult& r) {
  std::cerr << "trajan optimise: " << r.solved_by << " ended with " << r.solver.status << " ("
            << to_string(r.solver.termination) << ") after " << r.solver.iterations << " iterations, objective "
            << r.solver.objective << ", constraint violation " << r.solver.max_violation
            << "; nothing written\n";
  return kNotConverged;
}

int run_sweep(Problem problem, const OptimiseOptions& o, io::AtomicOutputs& outputs) {
  if (problem.optimise.objective != "time-jerk") {
    throw InvalidInput("--sweep varies the jerk weight of the time-jerk objective; the objective is " +
                       problem.optimise.objective);
  }
  if (!o.output.empty()) {
    throw InvalidInput("--output takes one trajectory; a --sweep writes its rows to --summary");
  }
  std::vector<io::SummaryRow> rows;
  std::cout << std::setw(12) << "w_jerk" << std::setw(14) << "duration [s]" << std::setw(16) << "jerk cost"
            << std::setw(18) << "status\n";
  for (double w : o.sweep) {
    if (!(w >= 0.0) || !std::isfinite(w)) {
      std::ostringstream m;
      m << "--sweep weight " << w << " must be finite and non-negative";
      throw InvalidInput(m.str());
    }
    problem.optimise.weight_jerk = w;
    const optimise::OptimisationResult r = optimise::optimise(problem, nlp_options(problem, o.quiet));
    if (r.solver.termination != Termination::kSuccess) return report_failure(r);
    const TrajectorySummary s =
        summarise(r.trajectory, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
    double jerk_cost = 0.0;
    for (int i = 0; i < problem.num_joints(); ++i)
      jerk_cost += optimise::jerk_cost_weight(problem.limits.jerk[i]) * s.jerk_integral[i];
    std::ostringstream name;
    name << "time-jerk w_jerk=" << w;
    rows.push_back({name.str(), s});
    std::cout << std::setw(12) << w << std::setw(14) << std::setprecision(7) << s.duration << std::setw(16)
              << jerk_cost << std::setw(18) << r.solver.status << "\n";
  }
  if (!o.summary.empty()) outputs.add(o.summary, io::summary_csv(rows));
  outputs.commit();
  return kSuccess;
}

// path-min-time (issue 21): the problem's path (the program's moves, the lines and arcs of linear-circular, or the
// quintic joint path through the waypoints), parameterised in minimum time under the velocity and acceleration
// limits, when the problem names a robot its torque limits, and its jerk limits.
int run_path(const Problem& problem, const OptimiseOptions& o, io::AtomicOutputs& outputs,
             const std::optional<GcodeRun>& gcode) {
  std::optional<Robot> robot;
  const std::string robot_file = o.inputs.robot.empty() ? problem.robot_file : o.inputs.robot;
  if (gcode) robot = gcode->robot;
  else if (!robot_file.empty()) robot = io::load_robot(robot_file);
  const bool torque_limited = robot && has_torque_limits(*robot);
  const auto started = std::chrono::steady_clock::now();
  const PathMinTime timed = path_min_time(problem, gcode, torque_limited ? &*robot : nullptr, o.path_intervals, &std::cout);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const JerkStage& jerk = timed.jerk_stage;
  if (jerk.failed()) {
    std::cerr << "trajan optimise: path-min-time's jerk-limited stage ended with " << describe(jerk)
              << ", constraint violation " << jerk.solver.max_violation << "; nothing written\n";
    return kNotConverged;
  }
  const PiecewisePolynomial& trajectory = timed.trajectory;
  const TrajectorySummary summary =
      summarise(trajectory, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
  const TrajectorySamples samples = trajectory.sample(problem.sample_rate);
  std::cout << "path-min-time (reachability analysis, TOPP-RA): " << std::setprecision(9) << trajectory.duration()
            << " s along "
            << (gcode ? "the programmed tool path"
                      : problem.profile == "linear-circular" ? "the linear-circular path (lines and arcs)"
                                                             : "the joint path")
            << " through "
            << problem.waypoints.size() << " waypoints, " << o.path_intervals << " grid intervals" << (gcode ? " per run" : "") << ", "
            << std::setprecision(4) << 1e3 * seconds << " ms, slowed by " << std::setprecision(9) << timed.time_scale
            << " for every limit to hold between the grid points";
  if (torque_limited) {
    std::cout << ", torque limits of " << robot->name;
    if (!gcode) std::cout << " (" << timed.friction_passes << " friction passes)";
  }
  std::cout << "\n";
  if (robot && !torque_limited) std::cout << "robot " << robot->name << " has no torque limits: kinematic limits only\n";
  if (torque_limited) {
    // The torques of the written trajectory at its samples (between grid points the limits hold to the grid's
    // resolution only).
    double worst = 0.0;
    int joint = 0;
    for (Eigen::Index k = 0; k < samples.t.size(); ++k) {
      const Eigen::VectorXd tau = inverse_dynamics(*robot, samples.derivative[0].row(k).transpose(),
                                                   samples.derivative[1].row(k).transpose(),
                                                   samples.derivative[2].row(k).transpose());
      for (int i = 0; i < robot->num_joints(); ++i) {
        const double ratio = std::abs(tau[i]) / robot->links[i].torque_limit;
        if (ratio > worst) worst = ratio, joint = i;
      }
    }
    std::cout << "largest |tau| / limit at the samples: " << std::setprecision(6) << worst << " (joint " << joint + 1
              << ")\n";
  }
  if (jerk.ran) {
    std::cout << "jerk-limited stage: " << describe(jerk) << "; without jerk limits (TOPP-RA) " << std::setprecision(9)
              << jerk.seed_duration << " s\n";
  }
  if (!o.output.empty()) outputs.add(o.output, io::trajectory_csv(samples));
  if (!o.summary.empty()) outputs.add(o.summary, io::summary_csv({{"path-min-time", summary}}));
  outputs.commit();
  Problem shown = problem;
  shown.profile = "path-min-time";
  print_joint_summary(shown, summary, static_cast<std::size_t>(samples.t.size()));
  return kSuccess;
}

int run(Problem problem, const OptimiseOptions& o, io::AtomicOutputs& outputs) {
  OptimiseSpec& spec = problem.optimise;
  if (!o.objective.empty()) spec.objective = o.objective;
  if (!o.solver.empty()) spec.solver = o.solver;
  if (!o.seed.empty()) spec.seed = o.seed;
  if (o.duration > 0.0) spec.duration = o.duration;
  if (!o.weights.empty()) {
    if (o.weights.size() != 2) throw InvalidInput("--weights takes two numbers: time,jerk");
    spec.weight_time = o.weights[0];
    spec.weight_jerk = o.weights[1];
  }
  if (o.rate > 0.0) problem.sample_rate = o.rate;
  const std::optional<GcodeRun> gcode = replace_waypoints(problem, o.inputs);
  if (spec.objective == "path-min-time") {
    if (o.verify) throw InvalidInput("--verify bounds the via-point minimum time (min-time), not path-min-time");
    return run_path(problem, o, outputs, gcode);
  }
  if (gcode && gcode->stops()) {
    throw InvalidInput(gcode->program + ": the program stops (G4, M0, M1 or G82) before its end; optimise " +
                       spec.objective + " solves one run from rest to rest: split the program there, or use " +
                       "generate or path-min-time, which do");
  }
  if (o.verify && spec.objective != "min-time") {
    throw InvalidInput("--verify bounds the minimum time; the objective is " + spec.objective);
  }
  if (!o.sweep.empty()) return run_sweep(problem, o, outputs);

  if (gcode && spec.objective == "min-time") constrain_via_tool_speeds(problem, *gcode);
  optimise::OptimisationResult r = optimise::optimise(problem, nlp_options(problem, o.quiet));
  if (r.solver.termination != Termination::kSuccess) return report_failure(r);
  if (gcode && spec.objective == "min-time") {
    // The feeds bound the tool speed at the via points inside the NLP; inside the moves they (and the tool
    // acceleration limit) become lower bounds on the segment durations: a move too fast by a factor gets its
    // duration times that factor as a bound, and the NLP is solved again, until every move keeps its limits.
    constexpr int kRounds = 8;
    for (int round = 1; round <= kRounds; ++round) {
      const std::vector<double> ratios = task_space_ratios(r.trajectory, problem, *gcode, o.inputs.tool_acceleration);
      if (*std::max_element(ratios.begin(), ratios.end()) <= 1.0 + 1e-9) break;
      const std::vector<double> durations = optimise::states_along(r.trajectory, problem).durations;
      spec.min_segment_durations.resize(durations.size(), 0.0);
      for (std::size_t k = 0; k < durations.size(); ++k) {
        if (ratios[k] > 1.0) spec.min_segment_durations[k] = durations[k] * ratios[k] * (1.0 + 1e-6);
      }
      r = optimise::optimise(problem, nlp_options(problem, o.quiet));
      if (r.solver.termination != Termination::kSuccess) return report_failure(r);
      std::cout << "task-space limits, round " << round << ": segment duration bounds raised, optimum "
                << std::setprecision(9) << r.trajectory.duration() << " s\n";
    }
  }
  // What is left (smooth objectives, or rounds that did not settle) is met by one uniform time scaling.
  if (gcode) {
    r.trajectory = through_program(problem, *gcode, [&](const Problem& part, const GcodeRun& run) {
      return keep_feed_rates(r.trajectory, part, run, o.inputs.tool_acceleration);
    });
  }
  print_solver_summary(problem, r);
  std::optional<optimise::GridBound> bound;
  if (o.verify) {
    bound = print_bound(problem, r.trajectory, o.grid_steps, nlp_options(problem, true));
    // Not with a program's feeds, which the bound does not know and the time scaling above has met.
    if (bound->feasible && bound->duration < r.trajectory.duration() && r.start_duration && !gcode) {
      search_from_bound(problem, *bound, o.grid_steps, nlp_options(problem, true), r);
    }
  }
  const TrajectorySummary summary =
      summarise(r.trajectory, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
  const TrajectorySummary seed =
      summarise(r.seed, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
  const TrajectorySamples samples = r.trajectory.sample(problem.sample_rate);
  std::vector<io::SummaryRow> rows{{r.seed_profile, seed}, {spec.objective, summary}};
  if (bound && bound->feasible) {
    rows.push_back({"grid-bound", summarise(bound->trajectory, problem.limits, problem.start_acceleration(),
                                            problem.goal_acceleration())});
  }
  if (!o.output.empty()) outputs.add(o.output, io::trajectory_csv(samples));
  if (!o.summary.empty()) outputs.add(o.summary, io::summary_csv(rows));
  outputs.commit();
  Problem shown = problem;
  shown.profile = spec.objective;
  print_joint_summary(shown, summary, static_cast<std::size_t>(samples.t.size()));
  if (spec.objective == "min-time" && !gcode) print_structure(problem, r.trajectory);
  return kSuccess;
}

}  // namespace

void add_optimise_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<OptimiseOptions>();
  CLI::App* cmd = app.add_subcommand("optimise", "Optimise a trajectory through the problem's waypoints (min-time, "
                                                 "min-jerk, time-jerk) under its limits, with Ipopt or NLopt");
  cmd->alias("optimize");
  cmd->add_option("problem", options->problem, "Problem YAML (DESIGN.md; README: the optimise section)")->required();
  cmd->add_option("--objective", options->objective,
                  "min-time | min-jerk | time-jerk | path-min-time (default: the problem's)")
      ->check(CLI::IsMember({"min-time", "min-jerk", "time-jerk", "path-min-time"}));
  cmd->add_option("--solver", options->solver, "ipopt | nlopt | nlopt:slsqp | nlopt:mma | nlopt:ccsaq");
  cmd->add_option("--seed", options->seed, "Analytic profile that seeds the NLP, passing the via points (default double-s-stop)");
  cmd->add_option("--duration", options->duration, "Total time [s] for min-jerk")->check(CLI::PositiveNumber);
  cmd->add_option("--weights", options->weights, "time-jerk weights w_t,w_j")->delimiter(',');
  cmd->add_option("--sweep", options->sweep, "time-jerk: solve once per jerk weight, e.g. 0.001,0.01,0.1")
      ->delimiter(',');
  cmd->add_option("-o,--output", options->output, "Trajectory CSV to write; none by default");
  cmd->add_option("-s,--summary", options->summary, "Summary CSV: the seed's row and the optimum's");
  cmd->add_option("--rate", options->rate, "Sample rate in Hz of the trajectory CSV")->check(CLI::Range(1e-6, 1e6));
  cmd->add_flag("-q,--quiet", options->quiet, "No per-iteration progress on stderr");
  cmd->add_flag("--verify", options->verify,
                "min-time: an independent upper bound on the minimum time (piecewise-constant jerk on a fine grid, "
                "Ipopt) and the optimum's gap to it; where the bound is below, the search again from its via states "
                "(the result where shorter); adds a grid-bound row to --summary");
  cmd->add_option("--grid-steps", options->grid_steps, "Steps per segment of the --verify grid (default 100)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--path-intervals", options->path_intervals,
                  "path-min-time: grid intervals along the path (default 1000)")
      ->check(CLI::Range(1, 10000000));
  add_waypoint_input_options(cmd, options->inputs);
  cmd->callback([options, &exit_code] {
    exit_code = run_reporting_errors([&] {
      io::AtomicOutputs outputs;
      const io::ProblemFile file = io::load_problem(options->problem);
      const auto* problem = std::get_if<Problem>(&file);
      if (problem == nullptr) {
        throw InvalidInput(options->problem + ": optimise takes a joint-space problem (waypoints), not poses");
      }
      return naming_file(options->problem, [&] { return run(*problem, *options, outputs); });
    });
  });
}

}  // namespace trajan::cli
