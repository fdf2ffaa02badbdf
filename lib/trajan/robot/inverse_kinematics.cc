#include "trajan/robot/inverse_kinematics.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"
#include "trajan/robot/kinematics.h"

namespace trajan {
namespace {

// The task error and Jacobian, to first order e = J dq: [p_target - p; log(R_target R^T)] with the geometric
// Jacobian; the first 3 rows only for position_only; for axis_only the axis rows are z x z_target (the rotation that
// turns the tool axis z onto the target's) with the angular rows projected off z (turning about z changes nothing).
struct Task {
  bool position_only, axis_only;
  int rows() const { return position_only ? 3 : 6; }
};

Eigen::VectorXd task_error(const Eigen::Isometry3d& target, const Eigen::Isometry3d& pose, const Task& task) {
  Eigen::VectorXd e(task.rows());
  e.head<3>() = target.translation() - pose.translation();
  if (task.position_only) return e;
  if (task.axis_only) {
    const Eigen::Vector3d z = pose.linear().col(2), z_target = target.linear().col(2);
    e.tail<3>() = z.cross(z_target);
    // Past 90 degrees the cross product shrinks again: take the full angle along its direction.
    const double angle = std::atan2(e.tail<3>().norm(), z.dot(z_target));
    if (e.tail<3>().norm() > 0.0) e.tail<3>() *= angle / e.tail<3>().norm();
    return e;
  }
  e.tail<3>() = so3::log(target.linear() * pose.linear().transpose());
  return e;
}

Eigen::MatrixXd task_jacobian(const Robot& robot, const Eigen::VectorXd& q, const Task& task) {
  Eigen::MatrixXd J = geometric_jacobian(robot, q);
  if (task.position_only) return J.topRows(3);
  if (task.axis_only) {
    const Eigen::Vector3d z = forward_kinematics(robot, q).linear().col(2);
    J.bottomRows(3) = (Eigen::Matrix3d::Identity() - z * z.transpose()) * J.bottomRows(3);
  }
  return J;
}

Eigen::VectorXd clamped_to_limits(const Robot& robot, Eigen::VectorXd q) {
  for (int i = 0; i < q.size(); ++i) {
    const Link& l = robot.links[static_cast<std::size_t>(i)];
    q[i] = std::clamp(q[i], l.position_min, l.position_max);
  }
  return q;
}

// sqrt(det(J J^T)); for axis_only, whose angular rows lose the direction along the tool axis by construction, the
// product of all singular values but the smallest (an SVD only there: the determinant is the cheap common case).
double manipulability(const Eigen::MatrixXd& J, const Task& task) {
  if (!task.axis_only) return std::sqrt(std::max(0.0, (J * J.transpose()).determinant()));
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues();
  double product = 1.0;
  for (int k = 0; k + 1 < sigma.size(); ++k) product *= sigma[k];
  return product;
}

}  // namespace

IkResult inverse_kinematics(const Robot& robot, const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                            const IkOptions& o) {
  const int n = robot.num_joints();
  if (seed.size() != n) {
    throw InvalidInput("the IK seed has " + std::to_string(seed.size()) + " joints; robot " + robot.name + " has " +
                       std::to_string(n));
  }
  const Task task{o.position_only, o.axis_only && !o.position_only};
  IkResult r{clamped_to_limits(robot, seed), {}};
  Eigen::VectorXd e = task_error(target, forward_kinematics(robot, r.q), task);
  double cost = e.squaredNorm(), mu = o.initial_damping;
  const auto converged = [&](const Eigen::VectorXd& err) {
    return err.head<3>().norm() <= o.position_tolerance &&
           (o.position_only || err.tail<3>().norm() <= o.orientation_tolerance);
  };
  int rejected = 0;
  while (!converged(e) && r.summary.iterations < o.max_iterations) {
    ++r.summary.iterations;
    Eigen::MatrixXd J = task_jacobian(robot, r.q, task);
    // Joints at a limit that the step would push further are held (active set): their columns are dropped and the
    // step re-solved, so that the others still reduce the error instead of the projection stalling it.
    Eigen::VectorXd step;
    for (int pass = 0; pass <= n; ++pass) {
      const Eigen::MatrixXd normal = J.transpose() * J + mu * Eigen::MatrixXd::Identity(n, n);
      step = normal.ldlt().solve(J.transpose() * e);
      bool held = false;
      for (int i = 0; i < n; ++i) {
        const Link& l = robot.links[static_cast<std::size_t>(i)];
        if ((r.q[i] <= l.position_min && step[i] < 0.0) || (r.q[i] >= l.position_max && step[i] > 0.0)) {
          if (J.col(i).squaredNorm() > 0.0) held = true;
          J.col(i).setZero();
        }
      }
      if (!held) break;
    }
    const double largest = step.cwiseAbs().maxCoeff();
    if (largest > o.max_step) step *= o.max_step / largest;
    const Eigen::VectorXd trial = clamped_to_limits(robot, r.q + step);
    const Eigen::VectorXd trial_error = task_error(target, forward_kinematics(robot, trial), task);
    if (trial_error.squaredNorm() < cost) {
      r.q = trial;
      e = trial_error;
      cost = e.squaredNorm();
      mu = std::max(mu / 10.0, 1e-15);
      rejected = 0;
    } else {
      mu *= 10.0;
      // A step that no damping makes better: a local minimum of the error (out of reach, or a joint limit).
      if (++rejected > 20) break;
    }
  }
  IkSummary& s = r.summary;
  s.position_error = e.head<3>().norm();
  s.orientation_error = o.position_only ? 0.0 : e.tail<3>().norm();
  s.manipulability = manipulability(task_jacobian(robot, r.q, task), task);
  std::ostringstream m;
  if (converged(e)) {
    s.termination = Termination::kSuccess;
    m << "converged in " << s.iterations << " iterations";
  } else {
    s.termination = s.iterations >= o.max_iterations ? Termination::kNoConvergence : Termination::kFailure;
    m << "the tool stays " << s.position_error << " m";
    if (!o.position_only) m << " and " << s.orientation_error << " rad";
    m << " from the target after " << s.iterations << " iterations ("
      << (s.manipulability < 1e-6 ? "at a singularity" : "out of reach, or held by a joint limit")
      << ", manipulability " << s.manipulability << ")";
  }
  s.message = m.str();
  return r;
}

JointVelocity inverse_jacobian(const Robot& robot, const Eigen::VectorXd& q, const Eigen::VectorXd& twist,
                               bool position_only, double singular_threshold) {
  const Eigen::MatrixXd J = task_jacobian(robot, q, {position_only, false});
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  JointVelocity v;
  v.smallest_singular_value = sigma.size() ? sigma[sigma.size() - 1] : 0.0;
  const double floor2 = singular_threshold * singular_threshold;
  const double lambda2 = v.smallest_singular_value < singular_threshold
                             ? floor2 - v.smallest_singular_value * v.smallest_singular_value
                             : 0.0;
  v.damped = lambda2 > 0.0;
  // Damped pseudo-inverse V diag(sigma / (sigma^2 + lambda^2)) U^T (Nakamura & Hanafusa 1986).
  Eigen::VectorXd gain(sigma.size());
  for (int k = 0; k < sigma.size(); ++k) {
    const double d = sigma[k] * sigma[k] + lambda2;
    gain[k] = d > 0.0 ? sigma[k] / d : 0.0;
  }
  const Eigen::VectorXd task = position_only ? Eigen::VectorXd(twist.head(3)) : twist;
  v.qd = svd.matrixV() * gain.asDiagonal() * (svd.matrixU().transpose() * task);
  return v;
}

}  // namespace trajan
