#include "trajan/dynamics/mass_matrix.h"

#include <ceres/jet.h>

#include "trajan/dynamics/composite_rigid_body.h"

namespace trajan {

Eigen::MatrixXd mass_matrix(const RigidBodyModel& model, const Eigen::VectorXd& q) {
  return detail::composite_rigid_body<double>(model, q);
}

Eigen::MatrixXd mass_matrix(const Robot& robot, const Eigen::VectorXd& q) {
  return mass_matrix(RigidBodyModel(robot), q);
}

Eigen::MatrixXd mass_matrix(const Robot& robot, const Eigen::VectorXd& pi, const Eigen::VectorXd& q) {
  std::vector<InertialParameters> inertial;
  Eigen::VectorXd armature(robot.num_joints());
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Eigen::VectorXd x = pi.segment<kParametersPerLink>(kParametersPerLink * i);
    InertialParameters link;
    link.mass = x[0];
    link.first_moment = x.segment<3>(1);
    link.inertia << x[4], x[5], x[6], x[5], x[7], x[8], x[6], x[8], x[9];
    inertial.push_back(link);
    armature[i] = x[12];
  }
  return mass_matrix(RigidBodyModel(robot, inertial, armature), q);
}

std::vector<Eigen::MatrixXd> mass_matrix_derivatives(const Robot& robot, const Eigen::VectorXd& q) {
  const int n = robot.num_joints();
  using Jet = ceres::Jet<double, 1>;
  std::vector<Eigen::MatrixXd> dM;
  const RigidBodyModel model(robot);
  for (int k = 0; k < n; ++k) {
    VecX<Jet> qj(n);
    for (int i = 0; i < n; ++i) qj[i] = Jet(q[i], Eigen::Matrix<double, 1, 1>(i == k ? 1.0 : 0.0));
    const auto Mj = detail::composite_rigid_body<Jet>(model, qj);
    Eigen::MatrixXd d(n, n);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) d(r, c) = Mj(r, c).v[0];
    }
    dM.push_back(std::move(d));
  }
  return dM;
}

}  // namespace trajan
