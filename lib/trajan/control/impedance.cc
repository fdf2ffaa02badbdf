// Impedance control (Hogan 1985; the notes' Problem 2 by a target behaviour instead of a force): the tool behaves
// as the mass-spring-damper M_d e'' + D_d e' + K_d e = F, e = x - x_d, against whatever force F the environment
// exerts. With the model's M, h and the dynamically consistent inverse Jbar of J:
//   a = xdd_d + M_d^-1 (F - D_d e' - K_d e),  qdd_c = Jbar (a - Jdot qd) + posture,  tau = M qdd_c + h - J^T F,
// so that with an exact model xdd = J qdd + Jdot qd = a exactly (J (I - Jbar J) = 0).

#include "trajan/control/controllers.h"
#include "trajan/control/task_space_terms.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"

namespace trajan::control {
namespace {

class Impedance : public Controller {
 public:
  Impedance(Robot model, const ControllerSettings& s) : model_(std::move(model)), dynamics_(model_), s_(s) {}
  std::string name() const override { return "impedance"; }
  bool reads_force() const override { return true; }

  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d& force,
                         const DesiredState& d, const Eigen::VectorXd&) const override {
    const TaskState tool = task_state(model_, s_.task_axes, q, qd),
                    target = task_state(model_, s_.task_axes, d.q, d.qd);
    const Eigen::VectorXd F = on_axes(force, s_.task_axes);
    const Eigen::VectorXd e = tool.x - target.x, edot = tool.xd - target.xd;
    const Eigen::VectorXd xdd_d = target.J * d.qdd + target.Jdot * d.qd;
    const Eigen::VectorXd a =
        xdd_d + (F - s_.kv.cwiseProduct(edot) - s_.kp.cwiseProduct(e)).cwiseQuotient(s_.impedance_mass);
    const Eigen::MatrixXd M = mass_matrix(dynamics_, q);
    const Eigen::VectorXd qdd_c = dynamically_consistent_inverse(M, tool.J) * (a - tool.Jdot * qd);
    const Eigen::VectorXd h = inverse_dynamics(dynamics_, q, qd, Eigen::VectorXd::Zero(q.size()));
    return M * qdd_c + h - tool.J.transpose() * F +
           null_space_posture(M, tool.J, q, qd, d, s_.posture_kp, s_.posture_kv);
  }

 private:
  Robot model_;
  RigidBodyModel dynamics_;  // model_'s, built once for every call
  ControllerSettings s_;  // kp: the target stiffness K_d, kv: its damping D_d, impedance_mass: M_d
};

}  // namespace

std::unique_ptr<Controller> make_impedance(const Robot& model, const ControllerSettings& settings) {
  return std::make_unique<Impedance>(model, settings);
}

}  // namespace trajan::control
