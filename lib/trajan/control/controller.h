#pragma once

// The position controllers of the notes (§2): tau from the measured state and the desired trajectory. A controller
// may carry states of its own (the adaptive controller's parameter estimate), integrated with the plant.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "trajan/dynamics/workspace.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct DesiredState {
  Eigen::VectorXd q, qd, qdd;  // joint space
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Controller states (0 for all but the adaptive controller).
  virtual Eigen::VectorXd initial_states() const { return {}; }
  virtual Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const DesiredState& desired,
                                 const Eigen::VectorXd& states) const = 0;
  // d/dt of the states, given the plant's acceleration at this instant.
  virtual Eigen::VectorXd state_derivative(const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& /*qd*/,
                                           const Eigen::VectorXd& /*qdd*/, const DesiredState& /*desired*/,
                                           const Eigen::VectorXd& /*states*/) const {
    return {};
  }
};

struct ControllerSettings {
  std::string type = "computed-torque";  // none | pd | computed-torque | augmented-pd | workspace-pd |
                                         // augmented-workspace-pd | adaptive-computed-torque
  Eigen::VectorXd kp, kv;        // diagonal gains per joint (per task axis for workspace controllers)
  TaskAxes task_axes{0, 1, 2};   // workspace controllers: tool position axes forming x
  double adaptation_gain = 1.0;  // adaptive: Gamma^-1 = gain * I
};

// The controller by name, using `model` as its model of the robot (which may differ from the plant). Throws
// InvalidInput for an unknown name, gains of the wrong length or not positive.
std::unique_ptr<Controller> make_controller(const ControllerSettings& settings, const Robot& model);

}  // namespace trajan
