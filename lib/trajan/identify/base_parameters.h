#pragma once

// The base (identifiable) parameters of a robot: the regressor Y (13 columns per link, parameter_vector's order)
// has linearly dependent columns, so only combinations beta = pi_B + K pi_D are identifiable (Gautier & Khalil
// 1990; Gautier 1991 for the numerical method). They are found numerically: QR with column pivoting of Y stacked
// over random states, its columns scaled to unit norm (the rank decision must not depend on units) and columns of
// round-off size set to zero; pivots below a tolerance relative to the largest end the base set. The first r
// pivoted columns are the base set B, and K = R11^-1 R12 expresses the others through them, so that
// Y pi = Y_B beta for every state. The PUMA 560 has Gautier's 36 rigid-body base parameters, and 5 armatures and
// 12 friction coefficients beside them (Ia1 is grouped with the first link's inertia about its axis).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "trajan/robot/robot_model.h"

namespace trajan {

struct BaseParameters {
  std::vector<int> independent;  // indices into pi of the base columns B
  std::vector<int> dependent;    // the others, D
  Eigen::MatrixXd K;             // r x |D|: beta = pi_B + K pi_D
  std::vector<std::string> names;  // each beta as a combination, e.g. "Izz2 + 0.5*m2"
  int size() const { return static_cast<int>(independent.size()); }
  double smallest_pivot = 0.0;         // of the kept columns, relative to the largest (the rank gap's upper side)
  double largest_dropped_pivot = 0.0;  // of the dropped columns, relative to the largest (its lower side)
  Eigen::VectorXd of(const Eigen::VectorXd& pi) const;            // beta of a full parameter vector
  Eigen::MatrixXd map() const;                                    // B (r x p) with beta = B pi
  Eigen::MatrixXd regressor(const Eigen::MatrixXd& Y) const;      // Y_B (columns of Y)
};

// Names of the 13 parameters per link: m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz, fv, fc, Ia, with the link number.
std::vector<std::string> parameter_names(int num_joints);

// From the regressor at `samples` random states (q within the position limits, or [-pi, pi]; qd, qdd in [-1, 1] of
// the limits or units). Deterministic (fixed seed).
BaseParameters base_parameters(const Robot& robot, int samples = 0);

}  // namespace trajan
