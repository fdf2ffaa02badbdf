#pragma once

// The tool kept on a rigid plane (issue 19): the holonomic constraint phi(q) = n . (x(q) - p) = 0 with
// A(q) = dphi/dq = n^T J(q), and the constrained dynamics M qdd + h(q, qd) = tau + A^T lambda (h: Coriolis, gravity,
// friction), so that lambda is the plane's normal force on the tool (F = lambda n). It is integrated as the
// constraint-projected ODE: lambda follows from the acceleration-level constraint with Baumgarte stabilisation,
// A qdd = -n^T Jdot qd - 2 alpha phi' - alpha^2 phi, which pulls the drift phi back to zero instead of letting the
// integration error grow (index reduction to an ODE: CVODES, its root functions and the zero-order hold work as for
// free motion).

#include <Eigen/Core>

#include "trajan/dynamics/rigid_body_model.h"
#include "trajan/robot/robot_model.h"
#include "trajan/simulate/environment.h"

namespace trajan {

struct ConstrainedMotion {
  Eigen::VectorXd qdd;
  double multiplier = 0.0;          // lambda [N]
  double drift = 0.0, drift_rate = 0.0;  // phi [m], phi' [m/s]
};

// The motion under the torque tau0 + tau_per_force * lambda: a controller that reads the contact force makes the
// torque depend on lambda, affinely, and lambda on the torque; both are solved together, exactly. Throws
// std::runtime_error when A M^-1 (A^T + tau_per_force) is not positive (the constraint cannot be held). dynamics is
// the plant's precomputed chain.
ConstrainedMotion plane_constrained_motion(const Robot& plant, const RigidBodyModel& dynamics,
                                           const Environment& plane, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& qd, const Eigen::VectorXd& tau0,
                                           const Eigen::VectorXd& tau_per_force);

}  // namespace trajan
