// Hybrid position/force control by a selection matrix (Raibert & Craig 1981) on a compliant surface: along the
// plane (S = I - n n^T) a PD on the tool position, along the normal the force loop of explicit force control,
// both through J^T, with the model's gravity and friction compensated:
//   tau = N(q) + friction(qd) + J^T (S (Kp (x_d - x) + Kv (xd_d - xd)) - n n^T Kv xd - n (f_d + K_f (f_d - f) + K_i z))
//         + posture,   z' = f_d - f,   f = n . F, f_d = n . F_d.

#include "trajan/control/controllers.h"
#include "trajan/control/task_space_terms.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"

namespace trajan::control {
namespace {

class HybridSelection : public Controller {
 public:
  HybridSelection(Robot model, const ControllerSettings& s)
      : model_(std::move(model)), dynamics_(model_), s_(s), normal_(on_axes(s.surface_normal, s.task_axes)) {}
  std::string name() const override { return "hybrid-selection"; }
  bool reads_force() const override { return true; }
  Eigen::VectorXd initial_states() const override { return Eigen::VectorXd::Zero(1); }

  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d& force,
                         const DesiredState& d, const Eigen::VectorXd& z) const override {
    const TaskState tool = task_state(model_, s_.task_axes, q, qd),
                    target = task_state(model_, s_.task_axes, d.q, d.qd);
    const Eigen::MatrixXd S =
        Eigen::MatrixXd::Identity(normal_.size(), normal_.size()) - normal_ * normal_.transpose();
    const double f = s_.surface_normal.dot(force), f_d = s_.surface_normal.dot(d.force);
    const Eigen::VectorXd command =
        S * (s_.kp.cwiseProduct(target.x - tool.x) + s_.kv.cwiseProduct(target.xd - tool.xd)) -
        normal_ * (normal_.dot(s_.kv.cwiseProduct(tool.xd)) + f_d + s_.force_gain * (f_d - f) +
                   s_.force_integral_gain * z[0]);
    return gravity_torques(dynamics_, q) + joint_side_torques(dynamics_, qd) + tool.J.transpose() * command +
           null_space_posture(mass_matrix(dynamics_, q), tool.J, q, qd, d, s_.posture_kp, s_.posture_kv);
  }

  Eigen::VectorXd state_derivative(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::VectorXd&,
                                   const Eigen::Vector3d& force, const DesiredState& d,
                                   const Eigen::VectorXd&) const override {
    return Eigen::VectorXd::Constant(1, s_.surface_normal.dot(d.force - force));
  }

 private:
  Robot model_;
  RigidBodyModel dynamics_;  // model_'s, built once for every call
  ControllerSettings s_;
  Eigen::VectorXd normal_;  // on the task axes
};

}  // namespace

std::unique_ptr<Controller> make_hybrid_selection(const Robot& model, const ControllerSettings& settings) {
  return std::make_unique<HybridSelection>(model, settings);
}

}  // namespace trajan::control
