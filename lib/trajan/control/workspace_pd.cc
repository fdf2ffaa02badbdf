#include "trajan/control/controllers.h"
#include "trajan/dynamics/workspace.h"

namespace trajan::control {
namespace {

class WorkspacePd : public Controller {
 public:
  WorkspacePd(Robot model, TaskAxes axes, Eigen::VectorXd kp, Eigen::VectorXd kv, bool augmented)
      : model_(std::move(model)), axes_(std::move(axes)), kp_(std::move(kp)), kv_(std::move(kv)),
        augmented_(augmented) {}
  std::string name() const override { return augmented_ ? "augmented-workspace-pd" : "workspace-pd"; }
  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::Vector3d&,
                         const DesiredState& d, const Eigen::VectorXd&) const override {
    // Desired task trajectory from the joint one: x_d = f(q_d), xd_d = J qd_d, xdd_d = J qdd_d + Jdot qd_d.
    const TaskState desired = task_state(model_, axes_, d.q, d.qd);
    const TaskState actual = task_state(model_, axes_, q, qd);
    Eigen::VectorXd force = kv_.cwiseProduct(desired.xd - actual.xd) + kp_.cwiseProduct(desired.x - actual.x);
    if (augmented_) {
      const Eigen::VectorXd xdd_d = desired.J * d.qdd + desired.Jdot * d.qd;
      const WorkspaceDynamics w = workspace_dynamics(model_, axes_, q, qd);
      force += w.M * xdd_d + w.C * desired.xd + w.N;
    }
    return actual.J.transpose() * force;
  }

 private:
  Robot model_;
  TaskAxes axes_;
  Eigen::VectorXd kp_, kv_;
  bool augmented_;
};

}  // namespace

std::unique_ptr<Controller> make_workspace_pd(const Robot& model, const TaskAxes& axes, const Eigen::VectorXd& kp,
                                              const Eigen::VectorXd& kv, bool augmented) {
  return std::make_unique<WorkspacePd>(model, axes, kp, kv, augmented);
}

}  // namespace trajan::control
