#pragma once

// The inertial parameters of a link in the form the dynamics is linear in (Atkeson, An & Hollerbach 1986):
// mass m, first moment h = m c, and the inertia about the link frame's origin I_o = I_c + m (c.c 1 - c c^T).

#include <Eigen/Core>

#include "trajan/robot/robot_model.h"

namespace trajan {

struct InertialParameters {
  double mass = 0.0;                                   // [kg]
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();  // h = m c [kg m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();   // I_o [kg m^2], about the link origin
};

InertialParameters inertial_parameters(const Link& link);

// Columns of the regressor per link, in this order (13 per link): m, hx, hy, hz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz
// (about the link origin), viscous, coulomb, armature.
inline constexpr int kParametersPerLink = 13;
Eigen::VectorXd parameter_vector(const Robot& robot);

}  // namespace trajan
