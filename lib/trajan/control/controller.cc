#include "trajan/control/controller.h"

#include <sstream>

#include "trajan/control/controllers.h"
#include "trajan/core/error.h"

namespace trajan {
namespace {

class NoController : public Controller {
 public:
  explicit NoController(int n) : n_(n) {}
  std::string name() const override { return "none"; }
  Eigen::VectorXd torque(const Eigen::VectorXd&, const Eigen::VectorXd&, const DesiredState&,
                         const Eigen::VectorXd&) const override {
    return Eigen::VectorXd::Zero(n_);
  }

 private:
  int n_;
};

void check_gains(const ControllerSettings& s, int size) {
  for (const auto& [name, gains] : {std::pair{"kp", &s.kp}, std::pair{"kv", &s.kv}}) {
    if (gains->size() != size) {
      std::ostringstream m;
      m << "controller " << s.type << ": " << name << " has " << gains->size() << " gains; expected " << size;
      throw InvalidInput(m.str());
    }
    for (int i = 0; i < size; ++i) {
      if (!((*gains)[i] > 0.0) || !std::isfinite((*gains)[i])) {
        std::ostringstream m;
        m << "controller " << s.type << ": " << name << "[" << i << "] = " << (*gains)[i] << " must be positive";
        throw InvalidInput(m.str());
      }
    }
  }
}

}  // namespace

std::unique_ptr<Controller> make_controller(const ControllerSettings& s, const Robot& model) {
  const int n = model.num_joints();
  if (s.type == "none") return std::make_unique<NoController>(n);
  const bool workspace = s.type == "workspace-pd" || s.type == "augmented-workspace-pd";
  if (workspace) {
    for (int axis : s.task_axes) {
      if (axis < 0 || axis > 2) throw InvalidInput("task axes are 0 (x), 1 (y) or 2 (z), got " + std::to_string(axis));
    }
  }
  check_gains(s, workspace ? static_cast<int>(s.task_axes.size()) : n);
  if (s.type == "pd") return control::make_pd(s.kp, s.kv);
  if (s.type == "computed-torque") return control::make_computed_torque(model, s.kp, s.kv);
  if (s.type == "augmented-pd") return control::make_augmented_pd(model, s.kp, s.kv);
  if (workspace) return control::make_workspace_pd(model, s.task_axes, s.kp, s.kv, s.type == "augmented-workspace-pd");
  if (s.type == "adaptive-computed-torque") {
    if (!(s.adaptation_gain > 0.0)) {
      throw InvalidInput("adaptation_gain " + std::to_string(s.adaptation_gain) + " must be positive");
    }
    return control::make_adaptive_computed_torque(model, s.kp, s.kv, s.adaptation_gain);
  }
  throw InvalidInput("unknown controller '" + s.type +
                     "'; known: none, pd, computed-torque, augmented-pd, workspace-pd, augmented-workspace-pd, "
                     "adaptive-computed-torque");
}

}  // namespace trajan
