#include "trajan/control/controller.h"

#include <cmath>
#include <sstream>

#include "trajan/control/controllers.h"
#include "trajan/core/error.h"

namespace trajan {
namespace {

class NoController : public Controller {
 public:
  explicit NoController(int n) : n_(n) {}
  std::string name() const override { return "none"; }
  Eigen::VectorXd torque(const Eigen::VectorXd&, const Eigen::VectorXd&, const Eigen::Vector3d&,
                         const DesiredState&, const Eigen::VectorXd&) const override {
    return Eigen::VectorXd::Zero(n_);
  }

 private:
  int n_;
};

void check_gains(const ControllerSettings& s, int size) {
  const bool damping_only = s.type == "force";  // explicit force control has no position gain
  for (const auto& [name, gains] : {std::pair{"kp", &s.kp}, std::pair{"kv", &s.kv}}) {
    if (damping_only && gains == &s.kp) continue;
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

void check_force_settings(const ControllerSettings& s, bool on_task_axes) {
  auto fail = [&](const std::string& what) { throw InvalidInput("controller " + s.type + ": " + what); };
  auto non_negative = [&](const char* name, double x) {
    if (!(x >= 0.0) || !std::isfinite(x)) fail(std::string(name) + " = " + std::to_string(x) + " must be >= 0");
  };
  non_negative("kf", s.force_gain);
  non_negative("ki", s.force_integral_gain);
  non_negative("posture_kp", s.posture_kp);
  non_negative("posture_kv", s.posture_kv);
  if (!s.surface_normal.allFinite() || std::abs(s.surface_normal.norm() - 1.0) > 1e-9) {
    fail("the surface normal must be a unit vector");
  }
  if (on_task_axes) {
    Eigen::Vector3d outside = s.surface_normal;
    for (int axis : s.task_axes) outside[axis] = 0.0;
    if (outside.norm() > 1e-9) fail("the surface normal must lie along the task axes (task_axes)");
  }
  if (s.type == "impedance") {
    if (s.impedance_mass.size() != static_cast<int>(s.task_axes.size())) {
      fail("mass has " + std::to_string(s.impedance_mass.size()) + " entries; expected one per task axis (" +
           std::to_string(s.task_axes.size()) + ")");
    }
    for (int r = 0; r < s.impedance_mass.size(); ++r) {
      if (!(s.impedance_mass[r] > 0.0) || !std::isfinite(s.impedance_mass[r])) {
        fail("mass[" + std::to_string(r) + "] = " + std::to_string(s.impedance_mass[r]) + " must be positive");
      }
    }
  }
}

}  // namespace

bool uses_task_axes(const std::string& type) {
  return type == "workspace-pd" || type == "augmented-workspace-pd" || type == "force" || type == "impedance" ||
         type == "hybrid-selection";
}

bool is_force_controller(const std::string& type) {
  return type == "force" || type == "impedance" || type == "hybrid-constrained" || type == "hybrid-selection";
}

std::unique_ptr<Controller> make_controller(const ControllerSettings& s, const Robot& model) {
  const int n = model.num_joints();
  if (s.type == "none") return std::make_unique<NoController>(n);
  const bool workspace = uses_task_axes(s.type);
  if (workspace) {
    for (int axis : s.task_axes) {
      if (axis < 0 || axis > 2) throw InvalidInput("task axes are 0 (x), 1 (y) or 2 (z), got " + std::to_string(axis));
    }
  }
  check_gains(s, workspace ? static_cast<int>(s.task_axes.size()) : n);
  if (is_force_controller(s.type)) check_force_settings(s, workspace);
  if (workspace && static_cast<int>(s.task_axes.size()) > n) {
    throw InvalidInput("controller " + s.type + ": " + std::to_string(s.task_axes.size()) +
                       " task axes for a robot of " + std::to_string(n) + " joints");
  }
  if (s.type == "force") return control::make_force_control(model, s);
  if (s.type == "impedance") return control::make_impedance(model, s);
  if (s.type == "hybrid-constrained") return control::make_hybrid_constrained(model, s);
  if (s.type == "hybrid-selection") return control::make_hybrid_selection(model, s);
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
                     "adaptive-computed-torque, force, impedance, hybrid-constrained, hybrid-selection");
}

}  // namespace trajan
