#include "trajan/simulate/simulator.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "trajan/core/error.h"
#include "trajan/core/interruption.h"
#include "trajan/dynamics/forward_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/dynamics/workspace.h"
#include "trajan/robot/kinematics.h"
#include "trajan/simulate/frozen_friction.h"
#include "trajan/simulate/plane_constraint.h"
#include "trajan/simulate/stiffness_guarded_runge_kutta.h"

namespace trajan {
namespace {

// What the right-hand side needs; CVODES passes it back as user data.
struct Context {
  const Robot* plant;
  const RigidBodyModel* dynamics;  // the plant's, built once for every right-hand side
  const Controller* controller;
  const PiecewisePolynomial* desired;
  const Environment* environment;
  double start_time;
  bool saturate;
  bool in_contact;                             // compliant plane: the contact mode, switched at roots only
  std::optional<Eigen::VectorXd> held_torque;  // zero-order hold: the torque of the current control period
  std::string error;                           // an exception caught inside the right-hand side
  std::string cvodes_message;                  // CVODES's own last error text (instead of printing to stderr)
};

void keep_cvodes_message(int, const char*, const char*, char* message, void* user_data) {
  static_cast<Context*>(user_data)->cvodes_message = message;
}

struct Evaluation {
  Eigen::VectorXd tau, qdd, state_rate;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // contact force on the tool
  double multiplier = std::nan("");                 // rigid plane: lambda
};

DesiredState desired_at(const Context& c, double t) {
  DesiredState d = desired_state(*c.desired, t);
  if (c.environment->present()) d.force = c.environment->desired_contact_force(t - c.start_time);
  return d;
}

Eigen::VectorXd saturated(const Context& c, Eigen::VectorXd tau) {
  if (!c.saturate) return tau;
  for (int i = 0; i < tau.size(); ++i) {
    const double limit = c.plant->links[i].torque_limit;
    tau[i] = std::clamp(tau[i], -limit, limit);
  }
  return tau;
}

// The rigid plane: lambda depends on the torque and, through a controller that reads the force, the torque on
// lambda. The controller is affine in the force, so two evaluations give tau(lambda) = tau0 + g lambda exactly.
void evaluate_on_rigid_plane(const Context& c, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& s, const DesiredState& d, Evaluation& e) {
  const Environment& plane = *c.environment;
  const int n = c.plant->num_joints();
  Eigen::VectorXd tau0, per_force = Eigen::VectorXd::Zero(n);
  if (c.held_torque) {
    tau0 = *c.held_torque;
  } else {
    tau0 = c.controller->torque(q, qd, Eigen::Vector3d::Zero(), d, s);
    if (c.controller->reads_force()) per_force = c.controller->torque(q, qd, plane.normal, d, s) - tau0;
  }
  ConstrainedMotion m = plane_constrained_motion(*c.plant, *c.dynamics, plane, q, qd, tau0, per_force);
  e.tau = tau0 + m.multiplier * per_force;
  if (!c.held_torque) {
    const Eigen::VectorXd clamped = saturated(c, e.tau);
    if (clamped != e.tau) {  // the drives give less: the plane's force follows the torque actually applied
      e.tau = clamped;
      m = plane_constrained_motion(*c.plant, *c.dynamics, plane, q, qd, e.tau, Eigen::VectorXd::Zero(n));
    }
  }
  e.qdd = m.qdd;
  e.multiplier = m.multiplier;
  e.force = m.multiplier * plane.normal;
}

// The torque applied at state y: the one held over the period, else the controller's, saturated as the drives
// deliver it (the state's parts are copied for the controller only).
Eigen::VectorXd applied_torque(const Context& c, const Eigen::VectorXd& y, const Eigen::Vector3d& force,
                               const DesiredState& d) {
  if (c.held_torque) return *c.held_torque;
  const int n = c.plant->num_joints();
  return saturated(c, c.controller->torque(y.head(n), y.segment(n, n), force, d, y.tail(y.size() - 2 * n)));
}

// Evaluated in every right-hand side: the state's parts are views, copied only where a function takes vectors.
Evaluation evaluate(Context& c, double t, const Eigen::VectorXd& y) {
  const int n = c.plant->num_joints();
  const auto q = y.head(n), qd = y.segment(n, n), s = y.tail(y.size() - 2 * n);
  // A held torque needs the desired state only for the controller's own states.
  const DesiredState d = c.held_torque && s.size() == 0 ? DesiredState{} : desired_at(c, t);
  Evaluation e;
  if (c.environment->type == Environment::Type::kRigidPlane) {
    evaluate_on_rigid_plane(c, q, qd, s, d, e);
  } else if (c.in_contact) {
    const TaskState tool = task_state(*c.plant, {0, 1, 2}, q, qd);
    e.force = compliant_contact_force(*c.environment, tool.x, tool.xd);
    e.tau = applied_torque(c, y, e.force, d);
    e.qdd = forward_dynamics(*c.dynamics, q, qd, e.tau + tool.J.transpose() * e.force);  // tau + J^T F
  } else {
    e.tau = applied_torque(c, y, e.force, d);
    e.qdd = forward_dynamics(*c.dynamics, q, qd, e.tau);
  }
  e.state_rate = c.controller->state_derivative(q, qd, e.qdd, e.force, d, s);
  return e;
}

// The torque a control instant holds, computed from the state there as a continuous controller's; in free space
// without evaluating the plant's acceleration.
Eigen::VectorXd commanded_torque(Context& c, double t, const Eigen::VectorXd& y) {
  c.held_torque.reset();
  if (c.environment->present()) return evaluate(c, t, y).tau;  // the force the controller reads depends on it
  return applied_torque(c, y, Eigen::Vector3d::Zero(), desired_at(c, t));
}

struct ToolMotion {
  Eigen::Vector3d x, xd;
};

ToolMotion tool_motion(const Robot& plant, const double* y) {
  const int n = plant.num_joints();
  const Eigen::Map<const Eigen::VectorXd> q(y, n), qd(y + n, n);
  return {forward_kinematics(plant, q).translation(), geometric_jacobian(plant, q).topRows<3>() * qd};
}

// Compliant plane: the signed distance and the normal force, whose zeros are where the contact mode switches.
int contact_roots(double, N_Vector y, double* g, void* user_data) {
  const Context& c = *static_cast<Context*>(user_data);
  const ToolMotion tool = tool_motion(*c.plant, N_VGetArrayPointer_Serial(y));
  g[0] = c.environment->signed_distance(tool.x);
  g[1] = contact_normal_force(*c.environment, tool.x, tool.xd);
  return 0;
}

// The contact mode after a root: crossing[k] is +1 where root function k rose through zero, -1 where it fell.
bool contact_after_root(bool in_contact, const int crossing[2], double signed_distance) {
  if (crossing[0] < 0) return true;                             // into the plane
  if (crossing[0] > 0 || crossing[1] < 0) return false;         // out of it, or the force fell to zero
  if (crossing[1] > 0 && signed_distance <= 0.0) return true;   // below the surface the force rose from zero
  return in_contact;                                            // the force crossed zero out of contact
}

// d/dt of (q, qd, controller states).
void state_rate(Context& c, double t, const Eigen::VectorXd& state, Eigen::Ref<Eigen::VectorXd> rate) {
  const int n = c.plant->num_joints();
  const Evaluation e = evaluate(c, t, state);
  rate.head(n) = state.segment(n, n);
  rate.segment(n, n) = e.qdd;
  if (state.size() > 2 * n) rate.tail(state.size() - 2 * n) = e.state_rate;
}

int right_hand_side(double t, N_Vector y, N_Vector ydot, void* user_data) {
  Context& c = *static_cast<Context*>(user_data);
  const long size = N_VGetLength_Serial(y);
  const Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer_Serial(y), size);
  Eigen::Map<Eigen::VectorXd> rate(N_VGetArrayPointer_Serial(ydot), size);
  try {
    state_rate(c, t, state, rate);
  } catch (const std::exception& ex) {
    c.error = ex.what();
    return -1;  // unrecoverable: CVODES stops with CV_RHSFUNC_FAIL
  }
  return rate.allFinite() ? 0 : 1;  // a non-finite rate is recoverable: CVODES retries with a smaller step
}

// RAII for the SUNDIALS objects of one run.
struct Solver {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver linear = nullptr;
  SUNNonlinearSolver nonlinear = nullptr;
  void* cvode = nullptr;
  ~Solver() {
    if (cvode) CVodeFree(&cvode);
    if (nonlinear) SUNNonlinSolFree(nonlinear);
    if (linear) SUNLinSolFree(linear);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

// CVODES's memory for the run, its method and tolerances from the options; CVODES's flag.
int set_up_cvodes(Solver& solver, Context& context, const SimulationOptions& options, double t0, bool compliant) {
  const bool bdf = options.resolved_method() == SimulationOptions::Method::kBdf;
  solver.cvode = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, solver.context);
  int flag = CVodeInit(solver.cvode, right_hand_side, t0, solver.y);
  if (flag == CV_SUCCESS) flag = CVodeSetUserData(solver.cvode, &context);
  if (flag == CV_SUCCESS) flag = CVodeSetErrHandlerFn(solver.cvode, keep_cvodes_message, &context);
  if (flag == CV_SUCCESS) flag = CVodeSStolerances(solver.cvode, options.relative_tolerance, options.absolute_tolerance);
  if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(solver.cvode, options.max_steps);
  if (flag == CV_SUCCESS && compliant) flag = CVodeRootInit(solver.cvode, 2, contact_roots);
  const long size = N_VGetLength_Serial(solver.y);
  if (flag == CV_SUCCESS && bdf) {
    solver.A = SUNDenseMatrix(size, size, solver.context);
    solver.linear = SUNLinSol_Dense(solver.y, solver.A, solver.context);
    flag = CVodeSetLinearSolver(solver.cvode, solver.linear, solver.A);
  } else if (flag == CV_SUCCESS) {
    solver.nonlinear = SUNNonlinSol_FixedPoint(solver.y, 0, solver.context);
    flag = CVodeSetNonlinearSolver(solver.cvode, solver.nonlinear);
  }
  return flag;
}

// The force and free-direction position errors of SimulationSummary, over the log rows.
void add_contact_figures(const Environment& environment, const SimulationLog& log, SimulationSummary& summary) {
  summary.has_environment = true;
  double force_squares = 0.0, free_squares = 0.0;
  for (std::size_t r = 0; r < log.t.size(); ++r) {
    force_squares += log.force_error[r] * log.force_error[r];
    free_squares += log.free_error[r] * log.free_error[r];
    summary.force_max_error = std::max(summary.force_max_error, std::abs(log.force_error[r]));
    summary.free_max_error = std::max(summary.free_max_error, log.free_error[r]);
    if (environment.type == Environment::Type::kRigidPlane) {
      summary.max_drift = std::max(summary.max_drift, std::abs(log.distance[r]));
    }
  }
  if (!log.t.empty()) {
    summary.force_rms_error = std::sqrt(force_squares / static_cast<double>(log.t.size()));
    summary.free_rms_error = std::sqrt(free_squares / static_cast<double>(log.t.size()));
  }
}

}  // namespace

void SimulationOptions::validate(int num_joints) const {
  auto positive = [](const char* name, double x) {
    if (!(x > 0.0) || !std::isfinite(x)) {
      std::ostringstream m;
      m << "simulate." << name << " = " << x << " must be positive and finite";
      throw InvalidInput(m.str());
    }
  };
  positive("rtol", relative_tolerance);
  positive("atol", absolute_tolerance);
  positive("max_wall_time", max_wall_time);
  if (!(control_rate >= 0.0) || !std::isfinite(control_rate) || control_rate > 1e6) {
    throw InvalidInput("simulate.control_rate = " + std::to_string(control_rate) + " Hz must lie in [0, 1e6] (0: continuous)");
  }
  if (max_steps < 1) throw InvalidInput("simulate.max_steps must be at least 1");
  if (method == Method::kRungeKutta4 && control_rate == 0.0) {
    throw InvalidInput("simulate.method rk4 integrates the periods of a zero-order hold: give simulate.control_rate");
  }
  if (method == Method::kRungeKutta4 && environment.type == Environment::Type::kCompliantPlane) {
    throw InvalidInput("simulate.method rk4 does not locate contact changes on a compliant plane: use bdf or adams");
  }
  for (const auto* v : {&initial_q, &initial_qd}) {
    if (*v && ((*v)->size() != num_joints || !(*v)->allFinite())) {
      throw InvalidInput("simulate initial state must have " + std::to_string(num_joints) + " finite entries");
    }
  }
  environment.validate();
}

SimulationOptions::Method SimulationOptions::resolved_method() const {
  if (method != Method::kAutomatic) return method;
  return control_rate > 0.0 && !environment.present() ? Method::kRungeKutta4 : Method::kBdf;
}

std::string SimulationSummary::brief_report() const {
  std::ostringstream m;
  m << "simulation " << to_string(termination) << " at t = " << final_time << " s: " << integrator << ", " << steps
    << " steps ("
    << error_test_failures << " rejected), " << rhs_evaluations << " right-hand sides, ";
  if (split_periods > 0) m << split_periods << " periods split at the friction's stiff part, ";
  m << wall_time << " s wall";
  if (!message.empty()) m << "; " << message;
  return m.str();
}

DesiredState desired_state(const PiecewisePolynomial& desired, double t) {
  if (t >= desired.end_time()) {
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(desired.num_joints());
    return {desired.derivative_on_segment(desired.num_segments() - 1, desired.end_time(), 0), zero, zero};
  }
  const double s = std::max(t, desired.start_time());
  return {desired.derivative(s, 0), desired.derivative(s, 1), desired.derivative(s, 2)};
}

SimulationResult simulate(const Robot& plant, const Controller& controller, const PiecewisePolynomial& desired,
                          const std::vector<double>& log_times, const SimulationOptions& options) {
  const int n = plant.num_joints();
  if (desired.num_joints() != n) {
    throw InvalidInput("the trajectory has " + std::to_string(desired.num_joints()) + " joints; the robot has " +
                       std::to_string(n));
  }
  if (log_times.empty() || !std::is_sorted(log_times.begin(), log_times.end())) {
    throw InvalidInput("simulation output times must be given in increasing order");
  }
  options.validate(n);
  const auto started = std::chrono::steady_clock::now();
  const double t0 = log_times.front();
  const DesiredState start = desired_state(desired, t0);
  const Eigen::VectorXd s0 = controller.initial_states();
  Eigen::VectorXd y0(2 * n + s0.size());
  y0 << options.initial_q.value_or(start.q), options.initial_qd.value_or(start.qd), s0;

  const Environment& environment = options.environment;
  const bool compliant = environment.type == Environment::Type::kCompliantPlane;
  const ToolMotion start_tool = tool_motion(plant, y0.data());
  const RigidBodyModel dynamics(plant);
  Context context{&plant, &dynamics, &controller, &desired, &environment, t0, options.saturate_torque,
                  compliant && starts_in_contact(environment, start_tool.x, start_tool.xd), std::nullopt, {}, {}};
  SimulationResult result;
  SimulationSummary& summary = result.summary;
  Solver solver;
  const auto fail = [&](const char* what, int flag) {
    summary.termination = Termination::kFailure;
    std::ostringstream m;
    char* name = CVodeGetReturnFlagName(flag);  // malloc'd by SUNDIALS: the caller frees it
    m << what << " returned " << name;
    std::free(name);
    if (!context.error.empty()) m << " (" << context.error << ")";
    if (!context.cvodes_message.empty()) m << ": " << context.cvodes_message;
    summary.message = m.str();
  };
  SUNContext_Create(nullptr, &solver.context);
  solver.y = N_VNew_Serial(y0.size(), solver.context);
  std::copy(y0.data(), y0.data() + y0.size(), N_VGetArrayPointer_Serial(solver.y));
  const SimulationOptions::Method method = options.resolved_method();
  const bool one_step = method == SimulationOptions::Method::kRungeKutta4;
  summary.integrator = one_step ? "RK4 per control period"
                                : method == SimulationOptions::Method::kBdf ? "CVODES BDF" : "CVODES Adams";
  int flag = one_step ? CV_SUCCESS : set_up_cvodes(solver, context, options, t0, compliant);
  if (flag != CV_SUCCESS) {
    fail("CVODES set-up", flag);
    return result;
  }

  const double period = options.control_rate > 0.0 ? 1.0 / options.control_rate : 0.0;
  const Eigen::Map<const Eigen::VectorXd> y(N_VGetArrayPointer_Serial(solver.y), y0.size());
  auto record = [&](double t) {
    const Evaluation e = evaluate(context, t, y);
    // A log row that is not finite is never written: the run stops there with the reason (issue 8).
    if (!y.allFinite() || !e.qdd.allFinite() || !e.tau.allFinite()) {
      throw std::runtime_error("the state, acceleration or torque is not finite (NaN or inf); the log ends before it");
    }
    SimulationLog& log = result.log;
    log.t.push_back(t);
    log.q.push_back(y.head(n));
    log.qd.push_back(y.segment(n, n));
    log.qdd.push_back(e.qdd);
    log.tau.push_back(e.tau);
    log.q_desired.push_back(desired_state(desired, t).q);
    log.controller_states.push_back(y.tail(y.size() - 2 * n));
    if (environment.present()) {
      const Eigen::Vector3d& normal = environment.normal;
      const Eigen::Vector3d x = forward_kinematics(plant, y.head(n)).translation();
      const Eigen::Vector3d x_error = forward_kinematics(plant, log.q_desired.back()).translation() - x;
      log.force.push_back(e.force);
      log.force_desired.push_back(environment.desired_contact_force(t - t0));
      log.distance.push_back(environment.signed_distance(x));
      log.multiplier.push_back(e.multiplier);
      log.force_error.push_back(normal.dot(log.force_desired.back() - e.force));
      log.free_error.push_back((x_error - normal.dot(x_error) * normal).norm());
    }
  };
  // Near rest the friction's stiff part is split off (free space, no controller states: there the rest of the rate
  // varies slowly within a period).
  FrozenFriction frozen_friction(dynamics);
  const bool split_friction = !environment.present() && y0.size() == 2 * n;
  std::optional<StiffnessGuardedRungeKutta> one_step_method;
  if (one_step) {
    one_step_method.emplace(static_cast<int>(y0.size()), period, options.max_steps,
                            split_friction ? &frozen_friction : nullptr);
  }
  // Banks the integrator's counters: CVODES's before CVodeReInit zeroes them.
  auto bank_counters = [&] {
    if (one_step) {  // the one-step method counts over the whole run
      summary.steps = one_step_method->steps();
      summary.rhs_evaluations = one_step_method->rate_evaluations();
      summary.error_test_failures = one_step_method->rejected_steps();
      summary.split_periods = one_step_method->split_periods();
      return;
    }
    long steps = 0, rhs = 0, rejected = 0;
    CVodeGetNumSteps(solver.cvode, &steps);
    CVodeGetNumRhsEvals(solver.cvode, &rhs);
    CVodeGetNumErrTestFails(solver.cvode, &rejected);
    summary.steps += steps;
    summary.rhs_evaluations += rhs;
    summary.error_test_failures += rejected;
  };
  // Holds the torque computed from the state at the start of a control period (saturated like a continuous one).
  auto hold = [&](double t) { context.held_torque = commanded_torque(context, t, y); };
  const StiffnessGuardedRungeKutta::Rate rate = [&context](double t, const Eigen::VectorXd& state,
                                                           Eigen::VectorXd& ydot) { state_rate(context, t, state, ydot); };
  const Eigen::Map<Eigen::VectorXd> state(N_VGetArrayPointer_Serial(solver.y), y0.size());

  double t = t0;
  long next_control = 1;  // index of the next control instant t0 + k / rate (computed, never accumulated)
  const double same_instant = 1e-9 * period;  // a log time this close to a control instant is that instant
  summary.final_time = t0;
  try {
    if (period > 0.0) hold(t0);
    record(t0);
    for (std::size_t k = 1; k < log_times.size(); ++k) {
      while (t < log_times[k]) {
        double target = log_times[k];
        const double control = t0 + static_cast<double>(next_control) * period;
        const bool control_now = period > 0.0 && control <= target + same_instant;
        if (control_now && control < target - same_instant) target = control;
        if (one_step) {
          if (!one_step_method->advance(rate, t, target, state)) break;
        } else {
          if (period > 0.0) CVodeSetStopTime(solver.cvode, target);
          if (compliant) CVodeSetStopTime(solver.cvode, target);  // never integrate past a log time into a kink
          flag = CVode(solver.cvode, target, solver.y, &t, CV_NORMAL);
          if (flag < 0) break;
        }
        if (flag == CV_ROOT_RETURN) {  // contact made or broken at t: the force has a kink, restart there
          int crossing[2] = {0, 0};
          CVodeGetRootInfo(solver.cvode, crossing);
          const double distance = environment.signed_distance(tool_motion(plant, y.data()).x);
          const bool now = contact_after_root(context.in_contact, crossing, distance);
          if (context.in_contact && !now) ++summary.contact_losses;
          context.in_contact = now;
          bank_counters();
          flag = CVodeReInit(solver.cvode, t, solver.y);
          if (flag < 0) break;
          continue;
        }
        t = target;  // CV_TSTOP_RETURN or CV_SUCCESS: the solution is at target
        if (control_now) {
          hold(t);
          ++next_control;
          if (one_step) continue;  // a one-step method has no history to restart
          bank_counters();
          flag = CVodeReInit(solver.cvode, t, solver.y);  // the torque steps: restart the multistep history
          if (flag < 0) break;
        }
      }
      if (flag < 0 || t < log_times[k]) break;
      record(log_times[k]);
      summary.final_time = log_times[k];
      if (stop_requested()) {
        summary.termination = Termination::kFailure;
        summary.message = "interrupted by " + stop_signal_name();
        break;
      }
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (elapsed > options.max_wall_time) {
        summary.termination = Termination::kNoConvergence;
        summary.message = "stopped at the wall-time bound of " + std::to_string(options.max_wall_time) + " s";
        break;
      }
    }
    if (flag < 0) {
      fail("CVode", flag);
      summary.final_time = t;
      summary.message += " at t = " + std::to_string(t) + " s";
    } else if (one_step && !one_step_method->failure().empty()) {
      summary.termination = Termination::kFailure;
      summary.final_time = t;
      summary.message = one_step_method->failure();
    }
  } catch (const std::exception& e) {  // the controller or dynamics failed while recording
    summary.termination = Termination::kFailure;
    summary.message = std::string("at t = ") + std::to_string(t) + " s: " + e.what();
  }
  bank_counters();
  summary.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const SimulationLog& log = result.log;
  summary.rms_error = summary.max_error = summary.max_torque = Eigen::VectorXd::Zero(n);
  for (std::size_t r = 0; r < log.t.size(); ++r) {
    const Eigen::VectorXd e = (log.q_desired[r] - log.q[r]).cwiseAbs();
    summary.rms_error += e.cwiseAbs2();
    summary.max_error = summary.max_error.cwiseMax(e);
    summary.max_torque = summary.max_torque.cwiseMax(log.tau[r].cwiseAbs());
    if (r > 0) {
      const double before = log.tau[r - 1].cwiseProduct(log.qd[r - 1]).cwiseAbs().sum();
      const double after = log.tau[r].cwiseProduct(log.qd[r]).cwiseAbs().sum();
      summary.energy += 0.5 * (before + after) * (log.t[r] - log.t[r - 1]);
    }
  }
  if (!log.t.empty()) summary.rms_error = (summary.rms_error / static_cast<double>(log.t.size())).cwiseSqrt();
  if (environment.present()) add_contact_figures(environment, log, summary);
  summary.max_torque_ratio = Eigen::VectorXd(n);
  for (int i = 0; i < n; ++i) {
    const double limit = plant.links[i].torque_limit;
    summary.max_torque_ratio[i] = std::isinf(limit) ? 0.0 : summary.max_torque[i] / limit;
  }
  return result;
}

}  // namespace trajan
