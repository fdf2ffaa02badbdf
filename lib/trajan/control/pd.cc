#include "trajan/control/controllers.h"

namespace trajan::control {
namespace {

class Pd : public Controller {
 public:
  Pd(Eigen::VectorXd kp, Eigen::VectorXd kv) : kp_(std::move(kp)), kv_(std::move(kv)) {}
  std::string name() const override { return "pd"; }
  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d&,
                         const DesiredState& d, const Eigen::VectorXd&) const override {
    return kv_.cwiseProduct(d.qd - qd) + kp_.cwiseProduct(d.q - q);
  }

 private:
  Eigen::VectorXd kp_, kv_;
};

}  // namespace

std::unique_ptr<Controller> make_pd(const Eigen::VectorXd& kp, const Eigen::VectorXd& kv) {
  return std::make_unique<Pd>(kp, kv);
}

}  // namespace trajan::control
