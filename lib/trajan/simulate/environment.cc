#include "trajan/simulate/environment.h"

#include <cmath>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {
namespace {

void require(bool ok, const char* field, double value, const char* rule) {
  if (ok) return;
  std::ostringstream m;
  m << "simulate.environment." << field << " = " << value << " " << rule;
  throw InvalidInput(m.str());
}

}  // namespace

std::string to_string(Environment::Type type) {
  switch (type) {
    case Environment::Type::kNone: return "none";
    case Environment::Type::kCompliantPlane: return "compliant-plane";
    case Environment::Type::kRigidPlane: return "rigid-plane";
  }
  return "?";
}

void Environment::validate() const {
  if (!present()) return;
  for (int k = 0; k < 3; ++k) require(std::isfinite(point[k]), "point", point[k], "must be finite");
  require(normal.allFinite() && std::abs(normal.norm() - 1.0) < 1e-9, "normal |n|", normal.norm(),
          "must be a unit vector");
  require(std::isfinite(desired_force), "desired_force", desired_force, "must be finite");
  require(force_ramp >= 0.0 && std::isfinite(force_ramp), "force_ramp", force_ramp, "must be >= 0 and finite");
  if (type == Type::kCompliantPlane) {
    require(stiffness > 0.0 && std::isfinite(stiffness), "stiffness", stiffness, "must be positive and finite");
    require(damping >= 0.0 && std::isfinite(damping), "damping", damping, "must be >= 0 and finite");
    require(friction >= 0.0 && std::isfinite(friction), "friction", friction, "must be >= 0 and finite");
    require(friction_smoothing > 0.0 && std::isfinite(friction_smoothing), "friction_smoothing", friction_smoothing,
            "must be positive and finite");
  } else {
    require(stabilisation >= 0.0 && std::isfinite(stabilisation), "stabilisation", stabilisation,
            "must be >= 0 and finite");
  }
}

Eigen::Vector3d Environment::desired_contact_force(double t) const {
  double s = 1.0;
  if (force_ramp > 0.0 && t < force_ramp) {
    const double u = std::max(t, 0.0) / force_ramp;
    s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);  // zero slope and curvature at both ends
  }
  return s * desired_force * normal;
}

double contact_normal_force(const Environment& e, const Eigen::Vector3d& x, const Eigen::Vector3d& xd) {
  return -e.stiffness * e.signed_distance(x) - e.damping * e.normal.dot(xd);
}

Eigen::Vector3d compliant_contact_force(const Environment& e, const Eigen::Vector3d& x, const Eigen::Vector3d& xd) {
  const double normal_force = contact_normal_force(e, x, xd);
  const Eigen::Vector3d slip = xd - e.normal.dot(xd) * e.normal;
  const double smoothing = e.friction_smoothing;
  return normal_force * (e.normal - e.friction * slip / std::sqrt(slip.squaredNorm() + smoothing * smoothing));
}

bool starts_in_contact(const Environment& e, const Eigen::Vector3d& x, const Eigen::Vector3d& xd) {
  return e.signed_distance(x) <= 0.0 && contact_normal_force(e, x, xd) >= 0.0;
}

}  // namespace trajan
