#include "trajan/robot/kinematics.h"

#include <ceres/jet.h>

namespace trajan {
namespace {

template <typename S>
Eigen::Matrix<S, 6, Eigen::Dynamic> geometric_jacobian_of(const Robot& robot, const VecX<S>& q) {
  const int n = robot.num_joints();
  const std::vector<Frame<S>> frames = link_frames(robot, q);
  const Frame<S> tool{robot.tool.linear().cast<S>(), robot.tool.translation().cast<S>()};
  const Vec3<S> tip = (frames.back() * tool).p;
  Eigen::Matrix<S, 6, Eigen::Dynamic> J(6, n);
  for (int i = 0; i < n; ++i) {
    const MotionSubspace s = motion_subspace(robot.links[i]);
    const Frame<S>& f = frames[i];
    const Vec3<S> w = f.R * s.angular.cast<S>();
    // Velocity of the tip = velocity of link i's origin + w x (tip - origin).
    const Vec3<S> v = f.R * s.linear.cast<S>() + w.cross(tip - f.p);
    J.template block<3, 1>(0, i) = v;
    J.template block<3, 1>(3, i) = w;
  }
  return J;
}

}  // namespace

MotionSubspace motion_subspace(const Link& link) {
  const Eigen::Matrix3d R = link.after.linear();
  const Eigen::Vector3d axis = R.transpose() * link.axis;  // the axis in link coordinates
  if (link.type == JointType::kPrismatic) return {Eigen::Vector3d::Zero(), axis};
  const Eigen::Vector3d origin = -R.transpose() * link.after.translation();  // joint origin in link coordinates
  return {axis, origin.cross(axis)};
}

Eigen::MatrixXd geometric_jacobian(const Robot& robot, const Eigen::VectorXd& q) {
  return geometric_jacobian_of<double>(robot, q);
}

Eigen::MatrixXd spatial_jacobian(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::MatrixXd J = geometric_jacobian(robot, q);
  const Eigen::Vector3d p = forward_kinematics(robot, q).translation();
  Eigen::MatrixXd Js(6, J.cols());
  for (int i = 0; i < J.cols(); ++i) {
    const Eigen::Vector3d w = J.block<3, 1>(3, i);
    Js.block<3, 1>(0, i) = J.block<3, 1>(0, i) - w.cross(p);
    Js.block<3, 1>(3, i) = w;
  }
  return Js;
}

Eigen::MatrixXd body_jacobian(const Robot& robot, const Eigen::VectorXd& q) {
  const Eigen::MatrixXd J = geometric_jacobian(robot, q);
  const Eigen::Matrix3d R = forward_kinematics(robot, q).linear();
  Eigen::MatrixXd Jb(6, J.cols());
  Jb.topRows<3>() = R.transpose() * J.topRows<3>();
  Jb.bottomRows<3>() = R.transpose() * J.bottomRows<3>();
  return Jb;
}

Eigen::MatrixXd geometric_jacobian_derivative(const Robot& robot, const Eigen::VectorXd& q,
                                              const Eigen::VectorXd& qd) {
  using Jet = ceres::Jet<double, 1>;
  VecX<Jet> qj(q.size());
  for (int i = 0; i < q.size(); ++i) qj[i] = Jet(q[i], Eigen::Matrix<double, 1, 1>(qd[i]));
  const Eigen::Matrix<Jet, 6, Eigen::Dynamic> J = geometric_jacobian_of<Jet>(robot, qj);
  Eigen::MatrixXd Jdot(6, q.size());
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < q.size(); ++c) Jdot(r, c) = J(r, c).v[0];
  }
  return Jdot;
}

Eigen::Isometry3d forward_kinematics(const Robot& robot, const Eigen::VectorXd& q) {
  const Frame<double> f = tool_frame<double>(robot, q);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = f.R;
  T.translation() = f.p;
  return T;
}

}  // namespace trajan
