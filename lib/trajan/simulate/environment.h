#pragma once

// What the tool can touch in a simulation (issue 19; the notes' Problems 2 and 3 need it): a plane in the base
// frame, either compliant (Kelvin-Voigt contact with Coulomb friction along it, only while the tool penetrates) or
// rigid (the tool is kept on it: a holonomic constraint whose force is a Lagrange multiplier). The tool point is the
// tool frame's origin; the desired contact force is a magnitude pressed into the plane, ramped up from zero.

#include <Eigen/Core>
#include <string>

namespace trajan {

struct Environment {
  enum class Type { kNone, kCompliantPlane, kRigidPlane };
  Type type = Type::kNone;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // [m] a point of the plane
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, out of the surface into free space
  double stiffness = 0.0;            // compliant: K [N/m]
  double damping = 0.0;              // compliant: D [N s/m]
  double friction = 0.0;             // compliant: Coulomb coefficient mu along the plane
  double friction_smoothing = 1e-4;  // [m/s] v_t / sqrt(|v_t|^2 + eps^2) in place of the unit slip direction
  double stabilisation = 100.0;      // rigid: Baumgarte rate alpha [1/s], phi'' + 2 alpha phi' + alpha^2 phi = 0
  double desired_force = 0.0;        // [N] pressed into the plane: the plane pushes back with this along +normal
  double force_ramp = 0.0;           // [s] the desired force rises from 0 by a quintic smoothstep over this time

  bool present() const { return type != Type::kNone; }
  // Throws InvalidInput naming the field (simulate.environment.<field>) and its value.
  void validate() const;
  // F_d(t) on the tool, base frame, t measured from the start of the simulation.
  Eigen::Vector3d desired_contact_force(double t) const;
  // n . (x - p): positive in free space.
  double signed_distance(const Eigen::Vector3d& tool) const { return normal.dot(tool - point); }
};

std::string to_string(Environment::Type type);

// The compliant plane's normal force K d + D d' at tool position x and velocity xd (d = -signed distance, the
// penetration). Contact is a mode: it starts where the tool enters the plane (the signed distance falls through
// zero) or, below the surface, where this force rises through zero; it ends where this force falls through zero or
// the tool leaves the plane. The simulator switches the mode only at those roots (CVODES root finding), so the force
// is smooth within every step and the kinks are where the integrator restarts.
double contact_normal_force(const Environment& environment, const Eigen::Vector3d& x, const Eigen::Vector3d& xd);

// The compliant plane's force on the tool in contact: f_n n plus Coulomb friction -mu f_n v_t / sqrt(|v_t|^2 +
// eps^2) against the sliding velocity v_t (zero out of contact).
Eigen::Vector3d compliant_contact_force(const Environment& environment, const Eigen::Vector3d& x,
                                        const Eigen::Vector3d& xd);

// The mode of a state met without a root (the start): on or below the plane with a normal force >= 0.
bool starts_in_contact(const Environment& environment, const Eigen::Vector3d& x, const Eigen::Vector3d& xd);

}  // namespace trajan
