#pragma once

// Constructors of the individual controllers, one file each; make_controller (controller.cc) picks by name.

#include <memory>

#include "trajan/control/controller.h"

namespace trajan::control {

// Proposition 3: tau = Kv edot + Kp e, e = q_d - q (no model).
std::unique_ptr<Controller> make_pd(const Eigen::VectorXd& kp, const Eigen::VectorXd& kv);
// tau = M(q) (qdd_d + Kv edot + Kp e) + C(q, qd) qd + N(q) + friction, by Newton-Euler on the model.
std::unique_ptr<Controller> make_computed_torque(const Robot& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kv);
// Proposition 4: tau = M(q) qdd_d + C(q, qd) qd_d + N(q) + friction + Kv edot + Kp e.
std::unique_ptr<Controller> make_augmented_pd(const Robot& model, const Eigen::VectorXd& kp, const Eigen::VectorXd& kv);
// tau = J^T (Kv exdot + Kp ex) on the tool position (the notes' PD control in workspace); with `augmented`,
// tau = J^T (Mt xdd_d + Ct xd_d + Nt + Kv exdot + Kp ex) (needs as many task axes as joints).
std::unique_ptr<Controller> make_workspace_pd(const Robot& model, const TaskAxes& axes, const Eigen::VectorXd& kp,
                                              const Eigen::VectorXd& kv, bool augmented);
// Proposition 5: tau = Y(q, qd, qdd_d + Kv edot + Kp e) pi_hat, pi_hat' = Gamma^-1 Y^T(q, qd, qdd) M_hat^-1 B^T P x.
std::unique_ptr<Controller> make_adaptive_computed_torque(const Robot& model, const Eigen::VectorXd& kp,
                                                          const Eigen::VectorXd& kv, double adaptation_gain);

// The force controllers (force_control.cc, impedance.cc, hybrid_constrained.cc, hybrid_selection.cc: each file
// states its law and source); they take their gains, task axes and surface normal from the settings, which
// make_controller has checked.
std::unique_ptr<Controller> make_force_control(const Robot& model, const ControllerSettings& settings);
std::unique_ptr<Controller> make_impedance(const Robot& model, const ControllerSettings& settings);
std::unique_ptr<Controller> make_hybrid_constrained(const Robot& model, const ControllerSettings& settings);
std::unique_ptr<Controller> make_hybrid_selection(const Robot& model, const ControllerSettings& settings);

}  // namespace trajan::control
