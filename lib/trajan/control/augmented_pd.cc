#include "trajan/control/controllers.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/coriolis_matrix.h"
#include "trajan/dynamics/mass_matrix.h"

namespace trajan::control {
namespace {

class AugmentedPd : public Controller {
 public:
  AugmentedPd(const Robot& model, Eigen::VectorXd kp, Eigen::VectorXd kv)
      : dynamics_(model), kp_(std::move(kp)), kv_(std::move(kv)) {}
  std::string name() const override { return "augmented-pd"; }
  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d&,
                         const DesiredState& d, const Eigen::VectorXd&) const override {
    // M(q) qdd_d + C(q, qd) qd_d + N(q): the closed loop is M edd + C edot + Kv edot + Kp e = 0 (Proposition 4).
    const Eigen::VectorXd feedforward = mass_matrix(dynamics_, q) * d.qdd + coriolis_matrix(dynamics_, q, qd) * d.qd +
                                        gravity_torques(dynamics_, q) + joint_side_torques(dynamics_, qd);
    return feedforward + kv_.cwiseProduct(d.qd - qd) + kp_.cwiseProduct(d.q - q);
  }

 private:
  RigidBodyModel dynamics_;
  Eigen::VectorXd kp_, kv_;
};

}  // namespace

std::unique_ptr<Controller> make_augmented_pd(const Robot& model, const Eigen::VectorXd& kp,
                                              const Eigen::VectorXd& kv) {
  return std::make_unique<AugmentedPd>(model, kp, kv);
}

}  // namespace trajan::control
