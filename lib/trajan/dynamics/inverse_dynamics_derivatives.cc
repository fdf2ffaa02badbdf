#include "trajan/dynamics/inverse_dynamics_derivatives.h"

#include <vector>

#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/link_motion.h"

namespace trajan {
namespace {

// [a] with [a] b = a x b, so that a x (every column of B) is [a] B.
Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

// Directions: 3 x 2n, one column per direction, q_1..q_n then qd_1..qd_n.
template <typename Directions>
InverseDynamicsDerivatives derivatives(const RigidBodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                       const Eigen::VectorXd& qdd) {
  const int n = model.num_joints(), m = 2 * n;
  std::vector<detail::LinkMotion> links(static_cast<std::size_t>(n));
  detail::link_motions(model, q, qd, qdd, model.gravity, links.data());

  // Forward: the derivatives of each link's velocity and acceleration, and of the wrench its own body needs. Link i
  // depends on the first i + 1 joints only: with the columns interleaved (q_j in 2j, qd_j in 2j + 1), on the first
  // 2 (i + 1) columns.
  Directions dw = Directions::Zero(3, m), dv = Directions::Zero(3, m), ddw = Directions::Zero(3, m),
             ddv = Directions::Zero(3, m);
  std::vector<Directions> own_moment(static_cast<std::size_t>(n), Directions::Zero(3, m)),
      own_force(static_cast<std::size_t>(n), Directions::Zero(3, m));
  Eigen::Vector3d previous_dw = Eigen::Vector3d::Zero(), previous_dv = -model.gravity;  // the base's
  for (int i = 0; i < n; ++i) {
    const detail::LinkMotion& s = links[static_cast<std::size_t>(i)];
    const int c = 2 * (i + 1), by_q = 2 * i, by_qd = 2 * i + 1;
    const Eigen::Matrix3d Rt = s.R.transpose(), RtP = Rt * skew(s.p);
    const Eigen::Vector3d &w = s.w, &v = s.v;
    const Eigen::Vector3d vs_w = w.cross(s.s_w), vs_v = w.cross(s.s_v) + v.cross(s.s_w);  // V_i x S_i
    // (X_i A_{i-1}) x S_i: the parent's acceleration in this link's coordinates.
    const Eigen::Vector3d a_w = Rt * previous_dw, a_v = Rt * (previous_dv + previous_dw.cross(s.p));
    const Eigen::Vector3d as_w = a_w.cross(s.s_w), as_v = a_w.cross(s.s_v) + a_v.cross(s.s_w);
    const Eigen::Matrix3d Jw = skew(s.s_w * qd[i]), Jv = skew(s.s_v * qd[i]);
    previous_dw = s.dw, previous_dv = s.dv;
    // body_wrench differentiated: n = I dw + h x dv + w x Iw + v x Iv, f = m dv - h x dw + w x Iv, with
    // Iw = I w + h x v and Iv = m v - h x w, collected by the derivative each term multiplies.
    const InertialParameters& body = model.bodies[static_cast<std::size_t>(i)].inertia;
    const Eigen::Matrix3d H = skew(body.first_moment), W = skew(w), V = skew(v);
    const Eigen::Vector3d Iw = body.inertia * w + body.first_moment.cross(v);
    const Eigen::Vector3d Iv = body.mass * v - body.first_moment.cross(w);
    const Eigen::Matrix3d moment_w = W * body.inertia - skew(Iw) - V * H, moment_v = W * H - skew(Iv) + body.mass * V;
    const Eigen::Matrix3d force_w = -skew(Iv) - W * H, force_v = body.mass * W;
    for (int k = 0; k < c; ++k) {  // column by column: fixed-size products the compiler unrolls
      // X_i applied to the parent's (moved to this origin, then rotated into this link's coordinates).
      Eigen::Vector3d Dw = Rt * dw.col(k), Dv = Rt * dv.col(k) - RtP * dw.col(k);
      Eigen::Vector3d Ddw = Rt * ddw.col(k), Ddv = Rt * ddv.col(k) - RtP * ddw.col(k);
      if (k == by_q) {
        Dw += vs_w, Dv += vs_v;
        Ddw += as_w, Ddv += as_v;
      } else if (k == by_qd) {
        Dw += s.s_w, Dv += s.s_v;
      }
      Ddv -= Jv * Dw + Jw * Dv;  // dV_i x S_i qd_i
      Ddw -= Jw * Dw;
      if (k == by_qd) Ddw += vs_w, Ddv += vs_v;  // V_i x S_i
      dw.col(k) = Dw, dv.col(k) = Dv, ddw.col(k) = Ddw, ddv.col(k) = Ddv;
      own_moment[static_cast<std::size_t>(i)].col(k) = body.inertia * Ddw + H * Ddv + moment_w * Dw + moment_v * Dv;
      own_force[static_cast<std::size_t>(i)].col(k) = body.mass * Ddv - H * Ddw + force_w * Dw + force_v * Dv;
    }
  }

  // Backward: the wrench each joint transmits, and its derivatives, from the tip.
  Eigen::MatrixXd derivative(n, m);
  Directions child_moment = Directions::Zero(3, m), child_force = Directions::Zero(3, m);
  Eigen::Vector3d n_child = Eigen::Vector3d::Zero(), f_child = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const detail::LinkMotion& s = links[static_cast<std::size_t>(i)];
    Eigen::Vector3d moment, force;
    detail::body_wrench(model.bodies[static_cast<std::size_t>(i)].inertia, s, moment, force);
    moment += n_child;
    force += f_child;
    const Eigen::Matrix3d P = skew(s.p);
    for (int k = 0; k < m; ++k) {
      Eigen::Vector3d d_moment = own_moment[static_cast<std::size_t>(i)].col(k) + child_moment.col(k);
      Eigen::Vector3d d_force = own_force[static_cast<std::size_t>(i)].col(k) + child_force.col(k);
      derivative(i, k) = detail::joint_torque(s, d_moment, d_force);
      // X_i^T (dF_i + S_i x* F_i dq_i): the transform to the parent turns with q_i.
      if (k == 2 * i) {
        d_moment += s.s_w.cross(moment) + s.s_v.cross(force);
        d_force += s.s_w.cross(force);
      }
      const Eigen::Vector3d parent_force = s.R * d_force;
      child_force.col(k) = parent_force;
      child_moment.col(k) = s.R * d_moment + P * parent_force;
    }
    detail::to_parent(s, moment, force);
    n_child = moment, f_child = force;
  }
  InverseDynamicsDerivatives result{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n)};
  for (int j = 0; j < n; ++j) {
    result.dtau_dq.col(j) = derivative.col(2 * j);
    result.dtau_dqd.col(j) = derivative.col(2 * j + 1);
  }
  for (int i = 0; i < n; ++i) result.dtau_dqd(i, i) += joint_friction_slope(model, i, qd[i]).first;
  return result;
}

// Up to 12 joints the directions are held inline: no allocation per product.
constexpr int kInlineJoints = 12;
using InlineDirections = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, 2 * kInlineJoints>;

}  // namespace

InverseDynamicsDerivatives inverse_dynamics_derivatives(const RigidBodyModel& model, const Eigen::VectorXd& q,
                                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  if (model.num_joints() <= kInlineJoints) return derivatives<InlineDirections>(model, q, qd, qdd);
  return derivatives<Eigen::Matrix<double, 3, Eigen::Dynamic>>(model, q, qd, qdd);
}

InverseDynamicsDerivatives inverse_dynamics_derivatives(const Robot& robot, const Eigen::VectorXd& q,
                                                        const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  return inverse_dynamics_derivatives(RigidBodyModel(robot), q, qd, qdd);
}

}  // namespace trajan
