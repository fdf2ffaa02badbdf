#pragma once

// Closed-loop simulation of the manipulator M(q) qdd + C qd + N + friction = tau under a controller tracking a
// desired trajectory, integrated with SUNDIALS CVODES.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "trajan/control/controller.h"
#include "trajan/core/piecewise_polynomial.h"
#include "trajan/core/termination.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct SimulationOptions {
  enum class Method { kBdf, kAdams };
  Method method = Method::kBdf;       // BDF with Newton and a dense linear solver; Adams with fixed-point iteration
  double relative_tolerance = 1e-8;   // CVODES local error test, relative part
  double absolute_tolerance = 1e-10;  // ... absolute part [rad, rad/s]
  double control_rate = 0.0;          // [Hz] 0: continuous control; > 0: torque held over each period (ZOH)
  bool saturate_torque = true;        // clamp |tau_i| to the plant's torque limit
  long max_steps = 100000;            // CVODES steps between two consecutive output times
  double max_wall_time = 600.0;       // [s]
  std::optional<Eigen::VectorXd> initial_q, initial_qd;  // default: the desired trajectory's first state
  // Throws InvalidInput naming the option and the rule.
  void validate(int num_joints) const;
};

// One row per output time: the plant's state and acceleration, the torque applied, the desired position.
struct SimulationLog {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd, tau, q_desired, controller_states;
};

struct SimulationSummary {
  Termination termination = Termination::kSuccess;
  std::string message;  // CVODES's own flag name on failure, with the time reached
  double final_time = 0.0;
  long steps = 0, rhs_evaluations = 0;
  double wall_time = 0.0;             // [s]
  Eigen::VectorXd rms_error, max_error;  // per joint, |q_desired - q| over the log
  Eigen::VectorXd max_torque, max_torque_ratio;  // per joint, max |tau| and its ratio to the torque limit
  double energy = 0.0;                // [J] integral of sum |tau_i qd_i| dt over the log (trapezoid rule)
  std::string brief_report() const;
};

struct SimulationResult {
  SimulationLog log;
  SimulationSummary summary;
};

// Desired state at t: the trajectory inside [start, end], its end state at rest after the end.
DesiredState desired_state(const PiecewisePolynomial& desired, double t);

// Simulates from the first of `log_times` to the last, recording at each. Never throws for numerical failure: the
// log up to the failure is kept and the summary says what happened and when.
SimulationResult simulate(const Robot& plant, const Controller& controller, const PiecewisePolynomial& desired,
                          const std::vector<double>& log_times, const SimulationOptions& options);

}  // namespace trajan
