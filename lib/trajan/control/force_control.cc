// Explicit force control (the notes' Problem 2; Siciliano & Villani, Robot Force Control, 1999, ch. 5): the
// desired contact force fed forward through J^T, a PI on the force error, damping of the tool velocity, and the
// model's gravity and friction compensated. The force of the environment on the tool is F; the robot presses
// with -F_d:  tau = N(q) + friction(qd) - J^T (F_d + K_f (F_d - F) + K_i z + K_v xdot) + posture,  z' = F_d - F.
// At rest against a surface, F = F_d (the integral removes what the model misses).

#include "trajan/control/controllers.h"
#include "trajan/control/task_space_terms.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"

namespace trajan::control {
namespace {

class ForceControl : public Controller {
 public:
  ForceControl(Robot model, const ControllerSettings& s) : model_(std::move(model)), dynamics_(model_), s_(s) {}
  std::string name() const override { return "force"; }
  bool reads_force() const override { return true; }
  Eigen::VectorXd initial_states() const override { return Eigen::VectorXd::Zero(s_.task_axes.size()); }

  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d& force,
                         const DesiredState& d, const Eigen::VectorXd& z) const override {
    const TaskState tool = task_state(model_, s_.task_axes, q, qd);
    const Eigen::VectorXd F = on_axes(force, s_.task_axes), F_d = on_axes(d.force, s_.task_axes);
    const Eigen::VectorXd push =
        F_d + s_.force_gain * (F_d - F) + s_.force_integral_gain * z + s_.kv.cwiseProduct(tool.xd);
    return gravity_torques(dynamics_, q) + joint_side_torques(dynamics_, qd) - tool.J.transpose() * push +
           null_space_posture(mass_matrix(dynamics_, q), tool.J, q, qd, d, s_.posture_kp, s_.posture_kv);
  }

  Eigen::VectorXd state_derivative(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                   const Eigen::Vector3d& force, const DesiredState& d,
                                   const Eigen::VectorXd&) const override {
    return on_axes(d.force - force, s_.task_axes);
  }

 private:
  Robot model_;
  RigidBodyModel dynamics_;  // model_'s, built once for every call
  ControllerSettings s_;
};

}  // namespace

std::unique_ptr<Controller> make_force_control(const Robot& model, const ControllerSettings& settings) {
  return std::make_unique<ForceControl>(model, settings);
}

}  // namespace trajan::control
