#pragma once

// A serial chain of revolute and prismatic joints (DESIGN.md, "Robot YAML"; URDF loads into the same model).
// Link i's frame is F_i = F_{i-1} * before_i * motion_i(q_i + offset_i) * after_i, where motion is a rotation about
// (or a translation along) the unit `axis` of the joint frame. Standard DH (Corke) is before = I,
// motion = Rz(theta) or Tz(d), after = Tz(d) Tx(a) Rx(alpha); modified DH (Craig) is before = Rx(alpha) Tx(a),
// after = Tz(d); URDF is before = the joint's origin, after = I.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace trajan {

enum class JointType { kRevolute, kPrismatic };

// The DH parameters a link was built from (kept so that a robot can be written back as robot YAML).
struct DhParameters {
  bool modified = false;  // Craig's convention
  double d = 0.0, a = 0.0, alpha = 0.0, theta = 0.0;
};

struct Link {
  std::string name;
  JointType type = JointType::kRevolute;
  Eigen::Isometry3d before = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  Eigen::Isometry3d after = Eigen::Isometry3d::Identity();
  double offset = 0.0;  // [rad | m] joint coordinate = q + offset
  std::optional<DhParameters> dh;  // set when the link came from DH parameters

  double mass = 0.0;                                    // [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();        // [m] centre of mass, link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();    // [kg m^2] about the COM, link frame axes
  double viscous = 0.0;    // [N m s/rad] joint-side viscous friction
  double coulomb = 0.0;    // [N m] joint-side Coulomb friction, coulomb qd / sqrt(qd^2 + coulomb_smoothing^2)
  double armature = 0.0;   // [kg m^2] rotor inertia reflected to the joint (Jm G^2)
  double torque_offset = 0.0;  // [N m | N] a constant torque in the joint's equation (a sensor or drive offset)

  // Joint limits (infinite when not given).
  double position_min = -INFINITY, position_max = INFINITY;
  double velocity_limit = INFINITY, acceleration_limit = INFINITY, jerk_limit = INFINITY, torque_limit = INFINITY;
};

struct Robot {
  std::string name;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // [m/s^2] in the base frame
  std::vector<Link> links;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // tool frame in the last link's frame
  // [rad/s | m/s] Coulomb friction is smoothed over this velocity (qd / sqrt(qd^2 + eps^2) in place of sign(qd)):
  // a discontinuous sign makes a simulation chatter at rest and stall; 0 gives the exact sign.
  double coulomb_smoothing = 1e-3;

  int num_joints() const { return static_cast<int>(links.size()); }
  // Throws InvalidInput naming the link and the rule: negative mass, inertia not symmetric positive semidefinite,
  // zero axis, negative friction or armature, limits out of order.
  void validate(const std::string& source) const;
};

// Standard (Corke) and modified (Craig) DH link transforms as before/after pairs.
void set_standard_dh(Link& link, double d, double a, double alpha, double theta);
void set_modified_dh(Link& link, double d, double a, double alpha, double theta);

}  // namespace trajan
