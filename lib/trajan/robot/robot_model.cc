#include "trajan/robot/robot_model.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {
namespace {

Eigen::Isometry3d translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}
Eigen::Isometry3d rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, axis));
}

}  // namespace

void set_standard_dh(Link& link, double d, double a, double alpha, double theta) {
  link.dh = DhParameters{false, d, a, alpha, theta};
  // F_i = F_{i-1} Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i): the joint moves theta (revolute) or d (prismatic).
  link.axis = Eigen::Vector3d::UnitZ();
  if (link.type == JointType::kRevolute) {
    link.before = Eigen::Isometry3d::Identity();
    link.after = translation(0, 0, d) * translation(a, 0, 0) * rotation(alpha, Eigen::Vector3d::UnitX());
  } else {
    link.before = rotation(theta, Eigen::Vector3d::UnitZ());
    link.after = translation(0, 0, d) * translation(a, 0, 0) * rotation(alpha, Eigen::Vector3d::UnitX());
  }
}

void set_modified_dh(Link& link, double d, double a, double alpha, double theta) {
  link.dh = DhParameters{true, d, a, alpha, theta};
  // F_i = F_{i-1} Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i) (Craig).
  link.axis = Eigen::Vector3d::UnitZ();
  link.before = rotation(alpha, Eigen::Vector3d::UnitX()) * translation(a, 0, 0);
  if (link.type == JointType::kRevolute) {
    link.after = translation(0, 0, d);
  } else {
    link.before = link.before * rotation(theta, Eigen::Vector3d::UnitZ());
    link.after = translation(0, 0, d);
  }
}

void Robot::validate(const std::string& source) const {
  auto fail = [&](std::size_t i, const std::string& rule) {
    std::ostringstream m;
    m << source << ": joints[" << i << "] (link " << i + 1;
    if (!links[i].name.empty()) m << ", " << links[i].name;
    m << "): " << rule;
    throw InvalidInput(m.str());
  };
  if (links.empty()) throw InvalidInput(source + ": a robot needs at least one joint");
  if (!gravity.allFinite()) throw InvalidInput(source + ": gravity must be finite");
  if (!(coulomb_smoothing >= 0.0) || !std::isfinite(coulomb_smoothing)) {
    throw InvalidInput(source + ": coulomb_smoothing must be zero or positive");
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link& l = links[i];
    std::ostringstream value;
    if (!(l.mass >= 0.0) || !std::isfinite(l.mass)) {
      value << "mass " << l.mass << " must be zero or positive";
      fail(i, value.str());
    }
    if (!l.com.allFinite() || !l.inertia.allFinite()) fail(i, "com and inertia must be finite");
    if ((l.inertia - l.inertia.transpose()).norm() > 1e-12 * std::max(1.0, l.inertia.norm())) {
      fail(i, "inertia must be symmetric");
    }
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertia).eigenvalues();
    const double tol = 1e-12 * std::max(1.0, eig.cwiseAbs().maxCoeff());
    if (eig.minCoeff() < -tol) {
      value << "inertia about the COM is not positive semidefinite (smallest eigenvalue " << eig.minCoeff() << ")";
      fail(i, value.str());
    }
    // The triangle inequality of principal moments is not enforced: published models break it (the PUMA 560's
    // link 1 carries only the inertia about its joint axis), and it does not affect the dynamics of the chain.
    if (!(std::abs(l.axis.norm() - 1.0) < 1e-9)) fail(i, "joint axis must be a unit vector");
    for (const auto& [name, x] : {std::pair{"viscous friction", l.viscous}, std::pair{"coulomb friction", l.coulomb},
                                  std::pair{"armature", l.armature}}) {
      if (!(x >= 0.0) || !std::isfinite(x)) {
        value << name << " " << x << " must be zero or positive";
        fail(i, value.str());
      }
    }
    if (!std::isfinite(l.torque_offset)) {
      value << "torque offset " << l.torque_offset << " must be finite";
      fail(i, value.str());
    }
    if (!(l.position_min < l.position_max)) {
      value << "position limits [" << l.position_min << ", " << l.position_max << "] must be increasing";
      fail(i, value.str());
    }
    for (const auto& [name, x] : {std::pair{"velocity", l.velocity_limit}, std::pair{"acceleration", l.acceleration_limit},
                                  std::pair{"jerk", l.jerk_limit}, std::pair{"torque", l.torque_limit}}) {
      if (!(x > 0.0)) {
        value << name << " limit " << x << " must be positive";
        fail(i, value.str());
      }
    }
  }
}

}  // namespace trajan
