#pragma once

// The controllers of the notes: position control (§2: tau from the measured state and the desired trajectory) and
// force and hybrid position/force control (Problems 2 and 3: they also read the contact force the tool feels). A
// controller may carry states of its own (the adaptive controller's parameter estimate, a force error integral),
// integrated with the plant.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "trajan/dynamics/workspace.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct DesiredState {
  Eigen::VectorXd q, qd, qdd;                          // joint space
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     // [N] contact force on the tool, base frame (force control)
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Controller states (0 for all but the adaptive controller).
  virtual Eigen::VectorXd initial_states() const { return {}; }
  // `force` is the measured contact force on the tool in the base frame (what a wrist sensor reads; zero in free
  // space). The force controllers are affine in it: the simulator relies on that to close the loop with a rigid
  // constraint, whose force depends on the torque.
  virtual Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d& force,
                                 const DesiredState& desired, const Eigen::VectorXd& states) const = 0;
  virtual bool reads_force() const { return false; }
  // d/dt of the states, given the plant's acceleration at this instant.
  virtual Eigen::VectorXd state_derivative(const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*qd*/,
                                           const Eigen::VectorXd& /*qdd*/, const Eigen::Vector3d& /*force*/,
                                           const DesiredState& /*desired*/, const Eigen::VectorXd& /*states*/) const {
    return {};
  }
};

struct ControllerSettings {
  std::string type = "computed-torque";  // none | pd | computed-torque | augmented-pd | workspace-pd |
                                         // augmented-workspace-pd | adaptive-computed-torque | force |
                                         // impedance | hybrid-constrained | hybrid-selection
  Eigen::VectorXd kp, kv;        // diagonal gains per joint (per task axis for workspace and task-space force
                                 // controllers: force and hybrid-selection use kv only as tool damping [N s/m])
  TaskAxes task_axes{0, 1, 2};   // workspace controllers: tool position axes forming x
  double adaptation_gain = 1.0;  // adaptive: Gamma^-1 = gain * I
  // Force control (Problems 2 and 3).
  Eigen::Vector3d surface_normal = Eigen::Vector3d::UnitZ();  // unit: the force-controlled direction
  double force_gain = 0.0;           // K_f, dimensionless: proportional feedback of the force error
  double force_integral_gain = 0.0;  // K_i [1/s]: integral feedback of the force error (force, hybrid-selection)
  Eigen::VectorXd impedance_mass;    // impedance: the target mass per task axis [kg]
  double posture_kp = 100.0, posture_kv = 20.0;  // [1/s^2], [1/s] joint posture in the null space of the task
};

// Whether the controller reads the contact force (and so needs an environment to press on).
bool is_force_controller(const std::string& type);
// Whether its gains are per task axis (workspace and task-space force controllers) rather than per joint.
bool uses_task_axes(const std::string& type);

// The controller by name, using `model` as its model of the robot (which may differ from the plant). Throws
// InvalidInput for an unknown name, gains of the wrong length or not positive.
std::unique_ptr<Controller> make_controller(const ControllerSettings& settings, const Robot& model);

}  // namespace trajan
