#include "simulate_command.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "exit_codes.h"
#include "trajan/core/error.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/io/atomic_file.h"
#include "trajan/io/log_csv.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/simulation_setup.h"

namespace trajan::cli {
namespace {

void check_joints(const io::JointSamples& s, const Robot& robot, const std::string& trajectory) {
  if (s.q.cols() != robot.num_joints()) {
    std::ostringstream m;
    m << trajectory << ": has " << s.q.cols() << " joints (q1..q" << s.q.cols() << "); robot " << robot.name
      << " has " << robot.num_joints();
    throw InvalidInput(m.str());
  }
}

std::string ratio(double x) {
  if (x == 0.0) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * x << "%";
  return s.str();
}

struct SimulateOptions {
  std::string problem, trajectory, controller, robot, log, summary;
  double rate = 0.0;
};

int run_simulate(const SimulateOptions& o) {
  io::SimulationSetup setup = io::load_simulation_setup(o.problem, o.robot);
  if (!o.controller.empty()) setup.controller.type = o.controller;
  const io::JointSamples samples = io::read_joint_samples(io::load_csv(o.trajectory, "the trajectory file"), true, false);
  check_joints(samples, setup.plant, o.trajectory);
  const PiecewisePolynomial desired = io::interpolate_samples(samples);
  std::vector<double> times = samples.t;
  if (o.rate > 0.0) {
    if ((samples.t.back() - samples.t.front()) * o.rate > 1e7) {
      throw InvalidInput("--rate " + std::to_string(o.rate) + " Hz over the trajectory gives more than 10 million log rows");
    }
    times.clear();
    for (long k = 0; samples.t.front() + k / o.rate <= samples.t.back() + 1e-12; ++k) times.push_back(samples.t.front() + k / o.rate);
  }
  const auto controller = make_controller(setup.controller, setup.model);
  const SimulationResult result = simulate(setup.plant, *controller, desired, times, setup.options);
  const SimulationSummary& s = result.summary;

  io::AtomicOutputs outputs;
  // The log is written even after a CVODES failure: up to the failure it is valid, and it shows what happened.
  if (!o.log.empty()) outputs.add(o.log, io::log_csv(result.log));
  if (!o.summary.empty()) {
    const int n = setup.plant.num_joints();
    std::string csv = "controller,termination,final_time";
    for (int i = 1; i <= n; ++i) {
      for (const char* c : {"rms_error", "max_error", "max_torque", "ratio_tau"}) csv += "," + std::string(c) + std::to_string(i);
    }
    csv += ",energy,integrator,steps,rhs_evaluations,wall_time";
    if (s.has_environment) {
      csv += ",force_rms_error,force_max_error,free_rms_error,free_max_error,max_drift,contact_losses";
    }
    csv += "\n";
    csv += controller->name() + "," + to_string(s.termination) + "," + io::format_number(s.final_time);
    for (int i = 0; i < n; ++i) {
      for (double x : {s.rms_error[i], s.max_error[i], s.max_torque[i], s.max_torque_ratio[i]}) csv += "," + io::format_number(x);
    }
    csv += "," + io::format_number(s.energy) + "," + s.integrator + "," + std::to_string(s.steps) + "," +
           std::to_string(s.rhs_evaluations) + "," + io::format_number(s.wall_time);
    if (s.has_environment) {
      for (double x : {s.force_rms_error, s.force_max_error, s.free_rms_error, s.free_max_error, s.max_drift}) {
        csv += "," + io::format_number(x);
      }
      csv += "," + std::to_string(s.contact_losses);
    }
    csv += "\n";
    outputs.add(o.summary, csv);
  }
  outputs.commit();

  std::cout << "robot " << setup.plant.name << ", controller " << controller->name() << ", "
            << result.log.t.size() << " log rows\n"
            << s.brief_report() << "\n";
  std::cout << std::left << std::setw(7) << "joint" << std::right << std::setw(14) << "rms error" << std::setw(14)
            << "max error" << std::setw(14) << "max |tau|" << std::setw(10) << "tau%" << "\n";
  for (int i = 0; i < setup.plant.num_joints(); ++i) {
    std::cout << std::left << std::setw(7) << i + 1 << std::right << std::setprecision(4) << std::setw(14)
              << s.rms_error[i] << std::setw(14) << s.max_error[i] << std::setw(14) << s.max_torque[i] << std::setw(10)
              << ratio(s.max_torque_ratio[i]) << "\n";
  }
  std::cout << "energy " << s.energy << " J (integral of sum |tau qd|)\n";
  if (s.has_environment) {
    const Environment& e = setup.options.environment;
    std::cout << to_string(e.type) << ": normal force error rms " << s.force_rms_error << " N, max "
              << s.force_max_error << " N (desired " << e.desired_force << " N); tool error along the plane rms "
              << s.free_rms_error << " m, max " << s.free_max_error << " m";
    if (e.type == Environment::Type::kRigidPlane) std::cout << "; constraint drift max " << s.max_drift << " m";
    if (e.type == Environment::Type::kCompliantPlane) std::cout << "; contact losses " << s.contact_losses;
    std::cout << "\n";
  }
  if (s.termination != Termination::kSuccess) {
    std::cerr << "trajan: simulation did not reach the end: " << s.message << "\n";
    return kNotConverged;
  }
  return kSuccess;
}

int run_torques(const std::string& trajectory, const std::string& robot_path, const std::string& output) {
  const Robot robot = io::load_robot(robot_path);
  const io::JointSamples s = io::read_joint_samples(io::load_csv(trajectory, "the trajectory file"), true, true);
  check_joints(s, robot, trajectory);
  const int n = robot.num_joints();
  std::vector<Eigen::VectorXd> tau;
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    const int r = static_cast<int>(k);
    tau.push_back(inverse_dynamics(robot, s.q.row(r).transpose(), s.qd.row(r).transpose(), s.qdd.row(r).transpose()));
    peak = peak.cwiseMax(tau.back().cwiseAbs());
  }
  if (!output.empty()) {
    io::AtomicOutputs outputs;
    outputs.add(output, io::torque_csv(s.t, tau));
    outputs.commit();
  }
  std::cout << "robot " << robot.name << ", " << s.t.size() << " samples\n";
  std::cout << std::left << std::setw(7) << "joint" << std::right << std::setw(14) << "peak |tau|" << std::setw(12)
            << "limit" << std::setw(10) << "tau%" << "\n";
  bool within = true;
  for (int i = 0; i < n; ++i) {
    const double limit = robot.links[i].torque_limit;
    within = within && peak[i] <= limit;
    std::cout << std::left << std::setw(7) << i + 1 << std::right << std::setprecision(5) << std::setw(14) << peak[i]
              << std::setw(12) << limit << std::setw(10) << (std::isinf(limit) ? "-" : ratio(peak[i] / limit)) << "\n";
  }
  std::cout << (within ? "within every torque limit\n" : "TORQUE LIMITS EXCEEDED\n");
  return kSuccess;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand("simulate", "Simulate the closed loop (SUNDIALS CVODES; RK4 per period of a zero-order hold) tracking a trajectory CSV");
  cmd->add_option("problem", o->problem, "Problem YAML with robot: and simulate: sections")->required();
  cmd->add_option("--trajectory", o->trajectory, "Trajectory CSV to track (t, q, qd, optional qdd)")->required();
  cmd->add_option("--controller", o->controller, "Controller, overriding simulate.controller (default computed-torque)");
  cmd->add_option("--robot", o->robot, "Robot file (YAML or .urdf), overriding the problem's robot:");
  cmd->add_option("--log", o->log, "Log CSV to write (t, q, qd, qdd, tau, qdes, e; with an environment f, fd, "
                                   "distance, lambda)");
  cmd->add_option("--summary", o->summary, "Summary CSV to write (one row)");
  cmd->add_option("--rate", o->rate, "Log rate in Hz (default: the trajectory's sample times)")->check(CLI::Range(1e-6, 1e6));
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors([&] { return run_simulate(*o); }); });
}

void add_torques_command(CLI::App& app, int& exit_code) {
  auto trajectory = std::make_shared<std::string>();
  auto robot = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("torques", "Inverse dynamics along a trajectory CSV (t, q, qd, qdd)");
  cmd->add_option("trajectory", *trajectory, "Trajectory CSV")->required();
  cmd->add_option("--robot", *robot, "Robot file (YAML or .urdf)")->required();
  cmd->add_option("-o,--output", *output, "Torque CSV to write (t, tau1..taun)");
  cmd->callback([=, &exit_code] {
    exit_code = run_reporting_errors([&] { return run_torques(*trajectory, *robot, *output); });
  });
}

}  // namespace trajan::cli
