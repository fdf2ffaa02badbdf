#include "identify_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "exit_codes.h"
#include "trajan/core/error.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/identify/derivative_estimation.h"
#include "trajan/identify/excitation.h"
#include "trajan/identify/identifier.h"
#include "trajan/io/atomic_file.h"
#include "trajan/io/log_csv.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/text_file.h"

namespace trajan::cli {
namespace {

struct IdentifyOptions {
  std::string robot, log, validate, output, report, predicted, loss = "none", log_window, validate_window;
  double loss_scale = 2.0, cutoff = 0.0, prior = 1e-6;
  int order = 4, decimate = 1;
  bool consistent = false, offset = false, no_armature = false;
};

// One end of a time window: empty for open, else a number in seconds.
double window_end(const std::string& text, double open, const std::string& option, const std::string& window) {
  if (text.empty()) return open;
  std::size_t used = 0;
  double x = NAN;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(x)) {
    throw InvalidInput(option + " '" + window + "': expected START:END in seconds (either may be empty), e.g. 0:14");
  }
  return x;
}

// A time window "A:B" [s]: the samples with A <= t < B.
std::pair<double, double> parse_window(const std::string& text, const std::string& option) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    throw InvalidInput(option + " '" + text + "': expected START:END in seconds (either may be empty), e.g. 0:14");
  }
  const std::pair<double, double> w{window_end(text.substr(0, colon), -INFINITY, option, text),
                                    window_end(text.substr(colon + 1), INFINITY, option, text)};
  if (!(w.first < w.second)) throw InvalidInput(option + " '" + text + "': START must be before END");
  return w;
}

// The rows of d with window.first <= t < window.second.
IdentificationData cut(const IdentificationData& d, const std::vector<double>& t, const std::pair<double, double>& window,
                       const std::string& path, const std::string& option) {
  std::vector<int> rows;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] >= window.first && t[k] < window.second) rows.push_back(static_cast<int>(k));
  }
  if (rows.empty()) throw InvalidInput(path + ": no sample in " + option + " (after the filter's edges are trimmed)");
  IdentificationData out{Eigen::MatrixXd(rows.size(), d.q.cols()), Eigen::MatrixXd(rows.size(), d.q.cols()),
                         Eigen::MatrixXd(rows.size(), d.q.cols()), Eigen::MatrixXd(rows.size(), d.q.cols())};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const int r = static_cast<int>(k);
    out.q.row(r) = d.q.row(rows[k]), out.qd.row(r) = d.qd.row(rows[k]);
    out.qdd.row(r) = d.qdd.row(rows[k]), out.tau.row(r) = d.tau.row(rows[k]);
  }
  return out;
}

// The log's t, q, tau (and qd, qdd when both are logged; otherwise estimated by filtering the whole log), cut to
// the window.
IdentificationData read_log(const std::string& path, const Robot& robot, const FilterOptions& filter, bool* estimated,
                            const std::string& window, const std::string& option) {
  const io::CsvTable table = io::load_csv(path, "the log");
  const bool has_derivatives = table.columns.count("qd1") && table.columns.count("qdd1");
  const io::JointSamples s = io::read_joint_samples(table, has_derivatives, has_derivatives);
  const int n = static_cast<int>(s.q.cols());
  if (n != robot.num_joints()) {
    throw InvalidInput(path + ": has " + std::to_string(n) + " joints (q1..q" + std::to_string(n) + "); robot " +
                       robot.name + " has " + std::to_string(robot.num_joints()));
  }
  Eigen::MatrixXd tau(s.t.size(), n);
  for (int i = 0; i < n; ++i) {
    const std::string name = "tau" + std::to_string(i + 1);
    if (!table.columns.count(name)) throw InvalidInput(path + ": no column '" + name + "' (the log needs tau1..tau" + std::to_string(n) + ")");
    const std::vector<double>& c = table.column(name);
    for (std::size_t k = 0; k < c.size(); ++k) {
      if (!std::isfinite(c[k])) {
        throw InvalidInput(path + ":" + std::to_string(k + 2) + ": column '" + name + "' is not finite");
      }
      tau(static_cast<int>(k), i) = c[k];
    }
  }
  *estimated = !has_derivatives;
  const std::pair<double, double> w = window.empty() ? std::pair<double, double>{-INFINITY, INFINITY} : parse_window(window, option);
  if (has_derivatives) return cut({s.q, s.qd, s.qdd, tau}, s.t, w, path, option);
  const EstimatedStates e = estimate_derivatives(s.t, s.q, tau, filter);
  return cut({e.q, e.qd, e.qdd, e.tau}, e.t, w, path, option);
}

bool is_urdf(const std::string& path) { return path.size() >= 5 && path.compare(path.size() - 5, 5, ".urdf") == 0; }

// The identified robot in the form the nominal came in: robot YAML, or the nominal URDF with the identified values.
std::string identified_file(const Robot& identified, const std::string& nominal_path, const std::string& output) {
  if (is_urdf(nominal_path) != is_urdf(output)) {
    throw InvalidInput("--output " + output + ": the robot came from " + nominal_path + "; an identified robot is written "
                       "in the form it came in (" + (is_urdf(nominal_path) ? "URDF, .urdf" : "robot YAML") + ")");
  }
  if (!is_urdf(output)) return io::robot_yaml(identified);
  return io::robot_urdf(identified, io::read_text_file(nominal_path, "the robot file", io::kMaxDescriptionBytes),
                        nominal_path);
}

// The torques of a robot along a log's motion (rows: samples).
Eigen::MatrixXd robot_torques(const Robot& robot, const IdentificationData& d) {
  Eigen::MatrixXd tau(d.q.rows(), d.q.cols());
  for (int s = 0; s < d.q.rows(); ++s) {
    tau.row(s) = inverse_dynamics(robot, d.q.row(s).transpose(), d.qd.row(s).transpose(), d.qdd.row(s).transpose()).transpose();
  }
  return tau;
}

Eigen::VectorXd rms_error(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& measured) {
  return ((predicted - measured).colwise().squaredNorm() / static_cast<double>(measured.rows())).cwiseSqrt().transpose();
}

// Relative standard deviation in %; "-" for an estimate at zero, where it is meaningless.
std::string relative_std(double estimate, double std) {
  if (std::isnan(std)) return "not fitted";
  if (std::abs(estimate) < 1e-9 * std::max(1.0, std)) return "-";
  std::ostringstream s;
  s << std::setprecision(3) << 100.0 * std / std::abs(estimate) << "%";
  return s.str();
}

int run_identify(const IdentifyOptions& o) {
  const Robot nominal = io::load_robot(o.robot);
  FilterOptions filter;
  filter.order = o.order, filter.cutoff_hz = o.cutoff, filter.decimate = o.decimate;
  IdentificationOptions options;
  if (o.loss == "huber") {
    options.loss = IdentificationOptions::Loss::kHuber;
  } else if (o.loss == "cauchy") {
    options.loss = IdentificationOptions::Loss::kCauchy;
  } else if (o.loss != "none") {
    throw InvalidInput("--loss '" + o.loss + "': known losses are none, huber, cauchy");
  }
  options.loss_scale = o.loss_scale;
  options.physically_consistent = o.consistent;
  options.prior_weight = o.prior;
  options.torque_offset = o.offset;
  options.estimate_armature = !o.no_armature;
  bool estimated = false;
  const IdentificationData data = read_log(o.log, nominal, filter, &estimated, o.log_window, "--log-window");
  const IdentificationResult r = identify(nominal, data, options);
  const IdentificationSummary& s = r.summary;
  const int n = nominal.num_joints();

  io::AtomicOutputs outputs;
  if (!o.report.empty()) {
    // A base parameter the log does not excite keeps the nominal value: excited 0, no standard deviation.
    std::string csv = "parameter,estimate,std,rel_std_percent,excited\n";
    for (int k = 0; k < r.base.size(); ++k) {
      const bool excited = r.excited[k];
      const double rel = r.beta[k] != 0.0 ? 100.0 * r.beta_std[k] / std::abs(r.beta[k]) : INFINITY;
      csv += "\"" + r.base.names[k] + "\"," + io::format_number(r.beta[k]) + "," +
             (excited ? io::format_number(r.beta_std[k]) + "," + io::format_number(rel) : std::string(",")) + "," +
             (excited ? "1" : "0") + "\n";
    }
    for (int i = 0; o.offset && i < n; ++i) {
      const bool excited = !std::isnan(r.offset_std[i]);
      csv += "offset" + std::to_string(i + 1) + "," + io::format_number(r.offset[i]) + "," +
             (excited ? io::format_number(r.offset_std[i]) : "") + ",," + (excited ? "1" : "0") + "\n";
    }
    outputs.add(o.report, csv);
  }
  if (!o.output.empty()) {
    // The identified robot file must describe a real body (issue 8): positive semi-definite pseudo-inertias and
    // non-negative friction and armature, as the consistent fit guarantees; anything else is a bug here.
    if (!physically_consistent(parameter_vector(r.identified), n) || !parameter_vector(r.identified).allFinite()) {
      throw std::logic_error("the identified parameters are not physically consistent (a bug in trajan); " +
                             o.output + " not written");
    }
    outputs.add(o.output, identified_file(r.identified, o.robot, o.output));
  }
  Eigen::VectorXd validation_rms, file_rms, nominal_rms;
  if (!o.validate.empty()) {
    bool validation_estimated = false;
    const IdentificationData v = read_log(o.validate, nominal, filter, &validation_estimated, o.validate_window, "--validate-window");
    const Eigen::MatrixXd predicted = predicted_torques(nominal, r.base, r.beta, v, r.offset);
    // What the user takes away is the robot file: its torques beside the estimate's and the nominal robot's.
    const Eigen::MatrixXd file = robot_torques(r.identified, v);
    validation_rms = rms_error(predicted, v.tau);
    file_rms = rms_error(file, v.tau);
    nominal_rms = rms_error(robot_torques(nominal, v), v.tau);
    if (!o.predicted.empty()) {
      std::string csv = "sample";
      for (const char* column : {"tau", "tau_predicted", "tau_file"}) {
        for (int i = 1; i <= n; ++i) csv += std::string(",") + column + std::to_string(i);
      }
      csv += "\n";
      for (int k = 0; k < v.tau.rows(); ++k) {
        csv += std::to_string(k);
        for (const Eigen::MatrixXd* m : {&v.tau, &predicted, &file}) {
          for (int i = 0; i < n; ++i) csv += "," + io::format_number((*m)(k, i));
        }
        csv += "\n";
      }
      outputs.add(o.predicted, csv);
    }
  } else if (!o.predicted.empty()) {
    throw InvalidInput("--predicted needs --validate (the log whose torques are predicted)");
  }
  outputs.commit();

  std::cout << "robot " << nominal.name << ", " << data.q.rows() << " samples"
            << (estimated ? " (velocities and accelerations estimated by zero-phase filtering)" : "") << "\n";
  std::cout << r.base.size() << " base parameters; condition number of the weighted regressor "
            << std::setprecision(4) << s.condition_number << "\n";
  std::cout << std::left << std::setw(48) << "base parameter" << std::right << std::setw(14) << "estimate"
            << std::setw(14) << "std" << std::setw(12) << "rel std" << "\n";
  for (int k = 0; k < r.base.size(); ++k) {
    std::cout << std::left << std::setw(48) << r.base.names[k].substr(0, 47) << std::right << std::setprecision(6)
              << std::setw(14) << r.beta[k] << std::setw(14) << r.beta_std[k] << std::setw(12)
              << relative_std(r.beta[k], r.beta_std[k]) << "\n";
  }
  for (int i = 0; o.offset && i < n; ++i) {
    std::cout << std::left << std::setw(48) << "offset" + std::to_string(i + 1) << std::right << std::setw(14)
              << r.offset[i] << std::setw(14) << r.offset_std[i] << "\n";
  }
  for (int i = 0; i < n; ++i) {
    std::cout << "joint " << i + 1 << ": noise sigma " << s.noise_sigma[i] << ", residual RMS " << s.residual_rms[i];
    if (validation_rms.size()) {
      std::cout << "; validation RMS: estimate " << validation_rms[i] << ", robot file " << file_rms[i] << ", nominal "
                << nominal_rms[i];
    }
    std::cout << "\n";
  }
  if (s.file_deviation.maxCoeff() > 1e-6) {
    std::cout << "the estimate is not physically realisable: the robot file (the nearest consistent set) differs from "
                 "it on this log by";
    for (int i = 0; i < n; ++i) std::cout << (i ? ", " : " ") << std::setprecision(3) << 100.0 * s.file_deviation[i] << "%";
    std::cout << " of the torque RMS (joints 1-" << n << "); --consistent estimates the consistent set itself\n";
  }
  std::cout << to_string(s.termination) << ": " << s.message << " (" << s.wall_time << " s)\n";
  return s.termination == Termination::kSuccess ? kSuccess : kNotConverged;
}

}  // namespace

void add_identify_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = app.add_subcommand("identify", "Identify the dynamic parameters from a log (Ceres)");
  cmd->add_option("--robot", o->robot, "Nominal robot file (YAML or .urdf)")->required();
  cmd->add_option("--log", o->log, "Log CSV: t, q1..qn, tau1..taun (qd, qdd optional)")->required();
  cmd->add_option("--validate", o->validate, "A second log to predict (it may be the same file, another window)");
  cmd->add_option("--log-window", o->log_window, "Fit on the samples with START <= t < END [s] (START:END, either may be empty)");
  cmd->add_option("--validate-window", o->validate_window, "Predict the --validate samples with START <= t < END [s]");
  cmd->add_option("-o,--output", o->output, "Identified robot to write, physically consistent: robot YAML, or .urdf for a URDF robot");
  cmd->add_option("--report", o->report, "Report CSV: base parameter, estimate, std, relative std %");
  cmd->add_option("--predicted", o->predicted, "With --validate: measured and predicted torques CSV");
  cmd->add_option("--loss", o->loss, "Robust loss: none (default), huber, cauchy");
  cmd->add_option("--loss-scale", o->loss_scale, "Where the robust loss bends, in noise sigmas (default 2)");
  cmd->add_flag("--consistent", o->consistent, "Fit a physically consistent full parameter set to the torques");
  cmd->add_flag("--offset", o->offset, "Estimate a constant torque offset per joint (written to the robot file as torque_offset)");
  cmd->add_flag("--no-armature", o->no_armature,
                "Keep the nominal rotor inertias (link-side joint torque sensors do not measure them)");
  cmd->add_option("--prior", o->prior, "Weight of the nominal robot as a prior (default 1e-6)");
  cmd->add_option("--cutoff", o->cutoff, "Low-pass cut-off in Hz for estimated derivatives (default min(10, rate/5))");
  cmd->add_option("--order", o->order, "Butterworth order (default 4)");
  cmd->add_option("--decimate", o->decimate, "Keep every k-th sample after filtering (default 1)");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors([&] { return run_identify(*o); }); });
}

void add_excite_command(CLI::App& app, int& exit_code) {
  auto robot = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto options = std::make_shared<ExcitationOptions>();
  auto rate = std::make_shared<double>(100.0);
  auto periods = std::make_shared<int>(1);
  CLI::App* cmd = app.add_subcommand("excite", "Design an exciting trajectory for identification (Fourier series, NLopt)");
  cmd->add_option("--robot", *robot, "Robot file with velocity and acceleration limits")->required();
  cmd->add_option("-o,--output", *output, "Trajectory CSV to write")->required();
  cmd->add_option("--harmonics", options->harmonics, "Harmonics per joint (default 5, at least 3)");
  cmd->add_option("--period", options->period, "Period in s (default 10)");
  cmd->add_option("--rate", *rate, "Sample rate of the CSV in Hz (default 100)")->check(CLI::Range(1e-3, 1e6));
  cmd->add_option("--periods", *periods, "Periods written (default 1)")->check(CLI::Range(1, 1000));
  cmd->add_option("--max-evaluations", options->max_evaluations, "NLopt evaluations, at most (default 3000)");
  cmd->callback([=, &exit_code] {
    exit_code = run_reporting_errors([&] {
      const Robot r = io::load_robot(*robot);
      const ExcitationResult e = design_excitation(r, *options);
      if (e.termination == Termination::kFailure) {
        std::cerr << "trajan: excitation design failed: " << e.message << "\n";
        return static_cast<int>(kNotConverged);
      }
      io::AtomicOutputs outputs;
      outputs.add(*output, io::trajectory_csv(e.excitation.sample(*rate, *periods)));
      outputs.commit();
      std::cout << "excitation for " << r.name << ": condition number " << e.initial_condition_number << " -> "
                << e.condition_number << " in " << e.evaluations << " evaluations (" << e.message << ")\n"
                << "largest limit ratio " << e.max_limit_ratio << " (position, velocity, acceleration)\n";
      return static_cast<int>(kSuccess);
    });
  });
}

}  // namespace trajan::cli
