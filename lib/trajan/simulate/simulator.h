#pragma once

// Closed-loop simulation of the manipulator M(q) qdd + C qd + N + friction = tau + J^T F under a controller
// tracking a desired trajectory, integrated with SUNDIALS CVODES. F is the contact force of the environment on the
// tool (zero in free space): a compliant plane (contact made and broken at roots of the signed distance and of the
// normal force, located by CVODES's root finding) or a rigid plane (plane_constraint.h).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "trajan/control/controller.h"
#include "trajan/core/piecewise_polynomial.h"
#include "trajan/core/termination.h"
#include "trajan/robot/robot_model.h"
#include "trajan/simulate/environment.h"

namespace trajan {

struct SimulationOptions {
  // CVODES: BDF with Newton and a dense linear solver, or Adams with fixed-point iteration; or, with a zero-order
  // hold and no compliant contact, the classic Runge-Kutta method on each control period, its step bounded by its
  // stiffness estimate (stiffness_guarded_runge_kutta.h: no restart at the torque steps; rtol and atol do not
  // apply to it). Automatic: RK4 for a hold in free space (faster and closer to a fine reference there), BDF
  // otherwise.
  enum class Method { kAutomatic, kBdf, kAdams, kRungeKutta4 };
  Method method = Method::kAutomatic;
  Method resolved_method() const;
  double relative_tolerance = 1e-8;   // CVODES local error test, relative part
  double absolute_tolerance = 1e-10;  // ... absolute part [rad, rad/s]
  double control_rate = 0.0;          // [Hz] 0: continuous control; > 0: torque held over each period (ZOH)
  bool saturate_torque = true;        // clamp |tau_i| to the plant's torque limit
  long max_steps = 100000;            // integrator steps between two consecutive output times
  double max_wall_time = 600.0;       // [s]
  std::optional<Eigen::VectorXd> initial_q, initial_qd;  // default: the desired trajectory's first state
  Environment environment;            // none by default: free motion
  // Throws InvalidInput naming the option and the rule.
  void validate(int num_joints) const;
};

// One row per output time: the plant's state and acceleration, the torque applied, the desired position; with an
// environment also the contact force on the tool and its desired value (base frame), the tool's signed distance
// from the plane, on a rigid plane the multiplier lambda (NaN otherwise), the normal force error n . (F_d - F) and
// the tool's position error along the plane |(I - n n^T)(x_d - x)| (x_d: the tool at q_desired).
struct SimulationLog {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, qd, qdd, tau, q_desired, controller_states;
  std::vector<Eigen::Vector3d> force, force_desired;
  std::vector<double> distance, multiplier, force_error, free_error;
};

struct SimulationSummary {
  Termination termination = Termination::kSuccess;
  std::string message;  // CVODES's own flag name (or the rk4 integrator's reason) on failure, with the time reached
  double final_time = 0.0;
  std::string integrator;  // "CVODES BDF", "CVODES Adams" or "RK4 per control period"
  long steps = 0, rhs_evaluations = 0;
  long error_test_failures = 0;       // CVODES steps rejected by its local error test (rk4: by its stiffness bound)
  long split_periods = 0;             // rk4: periods split at the friction's stiff part (near rest)
  double wall_time = 0.0;             // [s]
  Eigen::VectorXd rms_error, max_error;  // per joint, |q_desired - q| over the log
  Eigen::VectorXd max_torque, max_torque_ratio;  // per joint, max |tau| and its ratio to the torque limit
  double energy = 0.0;                // [J] integral of sum |tau_i qd_i| dt over the log (trapezoid rule)
  // With an environment, over the log rows: the normal force error |n . (F_d - F)| [N] and the tool position error
  // along the plane [m] (the log's force_error, free_error); on a rigid plane the largest constraint drift |phi|
  // [m]; contact losses: times the tool lost contact after touching (located by roots, so between log rows too).
  bool has_environment = false;
  double force_rms_error = 0.0, force_max_error = 0.0;
  double free_rms_error = 0.0, free_max_error = 0.0;
  double max_drift = 0.0;
  int contact_losses = 0;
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
