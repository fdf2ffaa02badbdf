#include "compare_command.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "exit_codes.h"
#include "program_following.h"
#include "progress.h"
#include "task_space_input.h"
#include "trajan/control/controller.h"
#include "trajan/core/error.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/io/atomic_file.h"
#include "trajan/io/comparison_page.h"
#include "trajan/io/comparison_report.h"
#include "trajan/io/log_csv.h"
#include "trajan/io/plots.h"
#include "trajan/io/problem_yaml.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/simulation_setup.h"
#include "trajan/io/trajectory_csv.h"
#include "trajan/optimise/optimiser.h"
#include "trajan/path/linear_circular_path.h"
#include "trajan/profiles/profile_registry.h"

namespace trajan::cli {
namespace {

namespace fs = std::filesystem;

struct CompareOptions {
  std::string problem;
  std::vector<std::string> profiles{"trapezoid", "lfpb",     "double-s", "cubic",
                                    "quintic",   "min-time", "min-jerk", "path-min-time"};
  std::string robot, controller, out;
  bool plots = true;
};

bool is_objective(const std::string& name) {
  return name == "min-time" || name == "min-jerk" || name == "time-jerk" || name == "path-min-time";
}

// What one profile gives: its trajectory, or why there is none.
struct Outcome {
  std::optional<PiecewisePolynomial> trajectory;
  std::string status = "ok", note;
};

// torque_robot: the problem's robot when it has torque limits (path-min-time keeps them), else none.
Outcome run_profile(const Problem& problem, const std::string& name, const std::optional<GcodeRun>& gcode,
                    const Robot* torque_robot) {
  Problem p = problem;
  try {
    if (name == "linear-circular") {  // the lines and arcs at its speed law, in polynomials (arcs to 1e-12 r)
      p.profile = name;
      return {polynomial_trajectory(linear_circular(p)), "ok", ""};
    }
    if (!is_objective(name)) {
      p.profile = name;
      return {generate(p), "ok", ""};
    }
    if (name == "path-min-time") {
      const PathMinTime t = path_min_time(p, gcode, torque_robot, 1000, nullptr);
      const std::string method = std::string(torque_robot ? "TOPP-RA with the robot's torque limits" : "TOPP-RA") +
                                 (t.jerk_stage.ran ? ", then the jerk-limited stage: " + describe(t.jerk_stage) : "");
      if (t.jerk_stage.failed()) {
        return {std::nullopt, "failed", method};
      }
      return {t.trajectory, "ok", method};
    }
    p.optimise.objective = name;
    const optimise::OptimisationResult r = optimise::optimise(p, optimise::solver_options(p.optimise.solver));
    if (r.solver.termination != Termination::kSuccess) return {std::nullopt, "failed", r.solved_by + ": " + r.solver.status};
    return {r.trajectory, "ok", r.solved_by + ": " + r.solver.status};
  } catch (const InvalidInput& e) {
    return {std::nullopt, "skipped", e.what()};
  }
}

io::TorqueFigures torque_figures(const Robot& robot, const TrajectorySamples& s) {
  const int n = robot.num_joints();
  io::TorqueFigures f{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (Eigen::Index k = 0; k < s.t.size(); ++k) {
    const Eigen::VectorXd tau = inverse_dynamics(robot, s.derivative[0].row(k).transpose(),
                                                 s.derivative[1].row(k).transpose(), s.derivative[2].row(k).transpose());
    f.peak = f.peak.cwiseMax(tau.cwiseAbs());
  }
  for (int i = 0; i < n; ++i) {
    f.limit[i] = robot.links[static_cast<std::size_t>(i)].torque_limit;
    f.ratio[i] = std::isfinite(f.limit[i]) ? f.peak[i] / f.limit[i] : 0.0;
  }
  return f;
}

int run(const CompareOptions& o) {
  const io::ProblemFile file = io::load_problem(o.problem);
  const auto* problem_ptr = std::get_if<Problem>(&file);
  if (problem_ptr == nullptr) throw InvalidInput(o.problem + ": compare takes a joint-space problem, not poses");
  Problem problem = *problem_ptr;
  // A problem that names a G-code program (gcode:) compares profiles through its points, as generate would take them
  // (each profile's own timing: generate's feed-rate slowing is for the profile of the problem).
  const std::optional<GcodeRun> gcode = replace_waypoints(problem, WaypointInputs{});
  if (gcode && gcode->stops()) {
    throw InvalidInput(gcode->program + ": the program stops (G4, M0, M1 or G82) before its end; compare runs each "
                       "profile from rest to rest through all its points: compare the runs between stops separately");
  }
  problem.validate();
  for (const std::string& name : o.profiles) {
    if (!is_objective(name) && name != "linear-circular") (void)find_profile(name);  // a typing slip: an error
  }

  std::optional<io::SimulationSetup> setup;
  if (!o.robot.empty() || !o.controller.empty() || io::problem_names_robot(o.problem)) {
    setup = io::load_simulation_setup(o.problem, o.robot);
    if (setup->plant.num_joints() != problem.num_joints()) {
      throw InvalidInput(o.problem + ": the problem has " + std::to_string(problem.num_joints()) + " joints, robot " +
                         setup->plant.name + " has " + std::to_string(setup->plant.num_joints()));
    }
    if (!o.controller.empty()) setup->controller.type = o.controller;
  }
  const bool simulate_profiles = setup && (!o.controller.empty() || setup->has_simulate_section);
  std::unique_ptr<Controller> controller;
  if (simulate_profiles) controller = make_controller(setup->controller, setup->model);

  std::error_code error;
  fs::create_directories(o.out, error);
  if (error) throw io::OutputError(o.out + ": cannot create the directory: " + error.message());

  std::vector<io::ComparisonRow> rows;
  std::vector<std::string> produced, simulated;
  double longest = 0.0;  // [s] the longest trajectory, for the plots' sample stride
  io::AtomicOutputs data;
  Progress progress("compare", static_cast<int>(o.profiles.size()));
  int failed = 0;
  for (const std::string& name : o.profiles) {
    progress.update(static_cast<int>(rows.size()), failed);
    const Outcome outcome =
        run_profile(problem, name, gcode, setup && has_torque_limits(setup->plant) ? &setup->plant : nullptr);
    if (outcome.status == "failed") ++failed;
    io::ComparisonRow row{name, outcome.status, outcome.note, std::nullopt, std::nullopt, std::nullopt};
    if (outcome.trajectory) {
      const PiecewisePolynomial& t = *outcome.trajectory;
      row.summary = summarise(t, problem.limits, problem.start_acceleration(), problem.goal_acceleration());
      const TrajectorySamples samples = t.sample(problem.sample_rate);
      data.add(fs::path(o.out) / (name + ".csv"), io::trajectory_csv(samples));
      produced.push_back(name);
      longest = std::max(longest, t.duration());
      if (setup) row.torque = torque_figures(setup->plant, samples);
      if (simulate_profiles) {
        const std::vector<double> times(samples.t.data(), samples.t.data() + samples.t.size());
        const SimulationResult sim = simulate(setup->plant, *controller, t, times, setup->options);
        const SimulationSummary& ss = sim.summary;
        row.tracking = io::TrackingFigures{ss.rms_error, ss.max_error, ss.energy, std::nullopt};
        if (ss.has_environment) {
          row.tracking->contact =
              io::ContactFigures{ss.force_rms_error, ss.force_max_error, ss.free_max_error, ss.contact_losses};
        }
        if (sim.summary.termination != Termination::kSuccess) {
          row.note += (row.note.empty() ? "" : "; ") + std::string("simulation: ") + sim.summary.message;
        }
        data.add(fs::path(o.out) / (name + "-log.csv"), io::log_csv(sim.log));
        simulated.push_back(name);
      }
    }
    rows.push_back(std::move(row));
  }
  progress.finish(static_cast<int>(rows.size()), failed);
  data.commit();

  std::vector<std::string> plots;
  if (o.plots && !produced.empty()) {
    const int stride = static_cast<int>(std::ceil(longest * problem.sample_rate / 1000.0));
    const bool contact = simulate_profiles && setup->options.environment.present();
    const io::PlotOutcome outcome = io::render_plots({o.out, produced, simulated, problem.limits, stride, contact});
    if (!outcome.problem.empty()) std::cerr << "trajan compare: no plots: " << outcome.problem << "\n";
    for (const std::string& f : outcome.files) {
      if (f.ends_with(".svg")) plots.push_back(f);
    }
  }
  io::AtomicOutputs report;
  report.add(fs::path(o.out) / "report.csv", io::comparison_csv(rows, problem.limits, setup.has_value(), simulate_profiles));
  report.add(fs::path(o.out) / "index.html",
             io::comparison_html("trajan compare: " + (problem.name.empty() ? o.problem : problem.name), rows,
                                 problem.limits, problem.units, setup.has_value(), simulate_profiles, plots));
  report.commit();

  std::cout << std::left << std::setw(18) << "profile" << std::setw(9) << "status" << std::right << std::setw(13)
            << "duration [s]" << std::setw(15) << "max violation";
  if (simulate_profiles) std::cout << std::setw(16) << "max |error|";
  const bool contact = io::has_contact_figures(rows);
  if (contact) std::cout << std::setw(16) << "max |F error|";
  std::cout << "  note\n";
  for (const io::ComparisonRow& r : rows) {
    std::cout << std::left << std::setw(18) << r.profile << std::setw(9) << r.status << std::right;
    if (r.summary) {
      std::cout << std::setw(13) << std::setprecision(6) << r.summary->duration << std::setw(15)
                << std::setprecision(3) << r.summary->max_violation;
    } else {
      std::cout << std::setw(13) << "-" << std::setw(15) << "-";
    }
    if (simulate_profiles) {
      if (r.tracking) {
        std::cout << std::setw(16) << std::setprecision(4) << r.tracking->max_error.maxCoeff();
      } else {
        std::cout << std::setw(16) << "-";
      }
    }
    if (contact) {
      if (r.tracking && r.tracking->contact) {
        std::cout << std::setw(16) << std::setprecision(4) << r.tracking->contact->force_max_error;
      } else {
        std::cout << std::setw(16) << "-";
      }
    }
    std::cout << "  " << r.note << "\n";
  }
  std::cout << "report: " << (fs::path(o.out) / "index.html").string() << "\n";
  return kSuccess;
}

}  // namespace

void add_compare_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Run several profiles and optimisers on one problem: report CSV, "
                                                "trajectories, plots and an HTML page");
  cmd->add_option("problem", o->problem, "Problem YAML")->required();
  cmd->add_option("--profiles", o->profiles,
                  "Profiles and objectives to compare (generate --list-profiles, linear-circular, min-time, "
                  "min-jerk, time-jerk, path-min-time)")
      ->delimiter(',');
  cmd->add_option("--robot", o->robot, "Robot file for the torque columns (default: the problem's robot:)");
  cmd->add_option("--controller", o->controller, "Controller to simulate each profile with (default: the problem's "
                                                 "simulate: section, if any)");
  cmd->add_option("--out", o->out, "Output directory (created if missing)")->required();
  cmd->add_flag("!--no-plots", o->plots, "Skip the gnuplot plots");
  cmd->callback([o, &exit_code] {
    exit_code = run_reporting_errors([&] { return naming_file(o->problem, [&] { return run(*o); }); });
  });
}

}  // namespace trajan::cli
