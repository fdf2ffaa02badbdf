#include <Eigen/Cholesky>

#include "trajan/control/controllers.h"
#include "trajan/core/error.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/dynamics/regressor.h"

namespace trajan::control {
namespace {

class AdaptiveComputedTorque : public Controller {
 public:
  AdaptiveComputedTorque(Robot model, Eigen::VectorXd kp, Eigen::VectorXd kv, double gain)
      : model_(std::move(model)), kp_(std::move(kp)), kv_(std::move(kv)), gain_(gain) {
    // P solves A^T P + P A = -I for A = [0 I; -Kp -Kv], joint by joint (diagonal gains): with P = [p11 p12; p12 p22],
    // p12 = 1 / (2 kp), p22 = (2 p12 + 1) / (2 kv) (the lower row of P is what B^T P x needs).
    p12_ = (0.5 * kp_.cwiseInverse());
    p22_ = (2.0 * p12_.array() + 1.0) / (2.0 * kv_.array());
    model_pi_ = parameter_vector(model_);
  }
  std::string name() const override { return "adaptive-computed-torque"; }
  // The estimated inertial parameters, 10 per link; friction and armature stay at the model's values.
  Eigen::VectorXd initial_states() const override { return inertial_part(parameter_vector(model_)); }

  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d&,
                         const DesiredState& d, const Eigen::VectorXd& pi_hat) const override {
    const Eigen::VectorXd a = d.qdd + kv_.cwiseProduct(d.qd - qd) + kp_.cwiseProduct(d.q - q);
    return regressor(model_, q, qd, a) * full(pi_hat);  // M_hat a + C_hat qd + N_hat (Proposition 5)
  }

  Eigen::VectorXd state_derivative(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                   const Eigen::Vector3d&, const DesiredState& d, const Eigen::VectorXd& pi_hat) const override {
    const Eigen::VectorXd e = d.q - q, edot = d.qd - qd;
    const Eigen::VectorXd BtPx = p12_.cwiseProduct(e) + p22_.cwiseProduct(edot);
    const Eigen::LLT<Eigen::MatrixXd> M_hat(mass_matrix(model_, full(pi_hat), q));
    if (M_hat.info() != Eigen::Success) {
      throw std::runtime_error("adaptive computed torque: the estimated mass matrix is no longer positive definite");
    }
    return gain_ * inertial_part(regressor(model_, q, qd, qdd).transpose() * M_hat.solve(BtPx));
  }

 private:
  // The 10 inertial entries of each link's 13 (parameter_vector's order).
  Eigen::VectorXd inertial_part(const Eigen::VectorXd& pi) const {
    const int n = model_.num_joints();
    Eigen::VectorXd x(10 * n);
    for (int i = 0; i < n; ++i) x.segment<10>(10 * i) = pi.segment<10>(kParametersPerLink * i);
    return x;
  }
  Eigen::VectorXd full(const Eigen::VectorXd& inertial) const {
    Eigen::VectorXd pi = model_pi_;
    for (int i = 0; i < model_.num_joints(); ++i) pi.segment<10>(kParametersPerLink * i) = inertial.segment<10>(10 * i);
    return pi;
  }

  Robot model_;
  Eigen::VectorXd kp_, kv_;
  double gain_;
  Eigen::VectorXd p12_, p22_, model_pi_;
};

}  // namespace

std::unique_ptr<Controller> make_adaptive_computed_torque(const Robot& model, const Eigen::VectorXd& kp,
                                                          const Eigen::VectorXd& kv, double adaptation_gain) {
  return std::make_unique<AdaptiveComputedTorque>(model, kp, kv, adaptation_gain);
}

}  // namespace trajan::control
