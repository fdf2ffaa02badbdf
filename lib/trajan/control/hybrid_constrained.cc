// Hybrid position/force control of a constrained manipulator (the notes' Problem 3; Murray, Li & Sastry 1994,
// ch. 4 section 5.3). The motion theta_d keeps the constraint (A(theta_d) thetadot_d = 0) and the desired
// constraint force is lambda_d = n . F_d, A = n^T J the plane's constraint. Computed torque on the constrained
// motion plus the force term, with lambda = n . F the measured multiplier (the plane's push on the tool; MLS write
// the force the robot applies, of the other sign):
//   tau = M (thetadd_d + Kv edot + Kp e) + h - A^T (lambda_d + K_f (lambda_d - lambda)),  e = theta_d - theta.
// Closed loop with an exact model: M (edd + Kv edot + Kp e) = -(1 + K_f) A^T (lambda - lambda_d), and on the
// constraint (A e = 0 to first order) both errors decay; from a consistent start both stay at zero.

#include "trajan/control/controllers.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/workspace.h"

namespace trajan::control {
namespace {

class HybridConstrained : public Controller {
 public:
  HybridConstrained(Robot model, const ControllerSettings& s) : model_(std::move(model)), dynamics_(model_), s_(s) {}
  std::string name() const override { return "hybrid-constrained"; }
  bool reads_force() const override { return true; }

  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d& force,
                         const DesiredState& d, const Eigen::VectorXd&) const override {
    const Eigen::VectorXd a = d.qdd + s_.kv.cwiseProduct(d.qd - qd) + s_.kp.cwiseProduct(d.q - q);
    const Eigen::Vector3d& n = s_.surface_normal;
    const double lambda = n.dot(force), lambda_d = n.dot(d.force);
    const Eigen::MatrixXd J = task_state(model_, {0, 1, 2}, q, qd).J;
    const Eigen::VectorXd At = J.transpose() * n;
    return inverse_dynamics(dynamics_, q, qd, a) - At * (lambda_d + s_.force_gain * (lambda_d - lambda));
  }

 private:
  Robot model_;
  RigidBodyModel dynamics_;  // model_'s, built once for every call
  ControllerSettings s_;
};

}  // namespace

std::unique_ptr<Controller> make_hybrid_constrained(const Robot& model, const ControllerSettings& settings) {
  return std::make_unique<HybridConstrained>(model, settings);
}

}  // namespace trajan::control
