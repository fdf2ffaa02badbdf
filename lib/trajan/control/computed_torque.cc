#include "trajan/control/controllers.h"
#include "trajan/dynamics/inverse_dynamics.h"

namespace trajan::control {
namespace {

class ComputedTorque : public Controller {
 public:
  ComputedTorque(const Robot& model, Eigen::VectorXd kp, Eigen::VectorXd kv)
      : model_(model), kp_(std::move(kp)), kv_(std::move(kv)) {}
  std::string name() const override { return "computed-torque"; }
  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d&,
                         const DesiredState& d, const Eigen::VectorXd&) const override {
    // With an exact model the closed loop is edd + Kv edot + Kp e = 0.
    const Eigen::VectorXd a = d.qdd + kv_.cwiseProduct(d.qd - qd) + kp_.cwiseProduct(d.q - q);
    return inverse_dynamics(model_, q, qd, a);
  }

 private:
  RigidBodyModel model_;
  Eigen::VectorXd kp_, kv_;
};

}  // namespace

std::unique_ptr<Controller> make_computed_torque(const Robot& model, const Eigen::VectorXd& kp,
                                                 const Eigen::VectorXd& kv) {
  return std::make_unique<ComputedTorque>(model, kp, kv);
}

}  // namespace trajan::control
