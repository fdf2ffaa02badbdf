#include "trajan/dynamics/mass_matrix.h"

#include <ceres/jet.h>

#include "trajan/dynamics/composite_rigid_body.h"

namespace trajan {

namespace {

struct ChainParameters {
  std::vector<InertialParameters> inertial;
  Eigen::VectorXd armature;
};

ChainParameters chain_parameters(const Robot& robot) {
  ChainParameters p{{}, Eigen::VectorXd(robot.num_joints())};
  for (int i = 0; i < robot.num_joints(); ++i) {
    p.inertial.push_back(inertial_parameters(robot.links[i]));
    p.armature[i] = robot.links[i].armature;
  }
  return p;
}

}  // namespace

Eigen::MatrixXd mass_matrix(const Robot& robot, const Eigen::VectorXd& q) {
  const ChainParameters p = chain_parameters(robot);
  return detail::composite_rigid_body<double>(robot, p.inertial, p.armature, q);
}

Eigen::MatrixXd mass_matrix(const Robot& robot, const Eigen::VectorXd& pi, const Eigen::VectorXd& q) {
  ChainParameters p{{}, Eigen::VectorXd(robot.num_joints())};
  for (int i = 0; i < robot.num_joints(); ++i) {
    const Eigen::VectorXd x = pi.segment<kParametersPerLink>(kParametersPerLink * i);
    InertialParameters link;
    link.mass = x[0];
    link.first_moment = x.segment<3>(1);
    link.inertia << x[4], x[5], x[6], x[5], x[7], x[8], x[6], x[8], x[9];
    p.inertial.push_back(link);
    p.armature[i] = x[12];
  }
  return detail::composite_rigid_body<double>(robot, p.inertial, p.armature, q);
}

std::vector<Eigen::MatrixXd> mass_matrix_derivatives(const Robot& robot, const Eigen::VectorXd& q) {
  const int n = robot.num_joints();
  using Jet = ceres::Jet<double, 1>;
  std::vector<Eigen::MatrixXd> dM;
  const ChainParameters p = chain_parameters(robot);
  for (int k = 0; k < n; ++k) {
    VecX<Jet> qj(n);
    for (int i = 0; i < n; ++i) qj[i] = Jet(q[i], Eigen::Matrix<double, 1, 1>(i == k ? 1.0 : 0.0));
    const auto Mj = detail::composite_rigid_body<Jet>(robot, p.inertial, p.armature, qj);
    Eigen::MatrixXd d(n, n);
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) d(r, c) = Mj(r, c).v[0];
    }
    dM.push_back(std::move(d));
  }
  return dM;
}

}  // namespace trajan
