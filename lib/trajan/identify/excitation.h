#pragma once

// Excitation trajectories for identification (Swevers, Ganseman, Tukel, De Schutter & Van Brussel 1997): per joint
// a finite Fourier series q_i(t) = q0_i + sum_l a_il / (w l) sin(w l t) - b_il / (w l) cos(w l t), w = 2 pi / period,
// periodic, starting and ending at rest on q0 (q(0) = q0, qd(0) = 0, qdd(0) = 0 fix a_i1, b_i1 and b_i2), with the
// remaining coefficients chosen to minimise the condition number of the base regressor stacked along the motion,
// under the joint position, velocity and acceleration limits (checked on a dense grid), with NLopt (COBYLA).

#include <Eigen/Core>
#include <string>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/core/termination.h"
#include "trajan/robot/robot_model.h"

namespace trajan {

struct ExcitationOptions {
  int harmonics = 5;          // L >= 3
  double period = 10.0;       // [s]
  int condition_samples = 100;  // states per period in the condition number
  int limit_samples = 1000;     // grid per period on which the limits are checked
  int max_evaluations = 3000;
  double max_wall_time = 60.0;  // [s]
  void validate() const;
};

struct Excitation {
  Eigen::VectorXd q0;
  Eigen::MatrixXd a, b;  // joints x harmonics
  double period = 0.0;
  // Position, velocity, acceleration and jerk of every joint at t (periodic).
  void evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd, Eigen::VectorXd& qddd) const;
  TrajectorySamples sample(double rate_hz, int periods) const;
};

struct ExcitationResult {
  Excitation excitation;
  double condition_number = 0.0, initial_condition_number = 0.0;
  double max_limit_ratio = 0.0;  // largest |q - q0| / range, |qd| / vmax, |qdd| / amax on the grid (<= 1)
  Termination termination = Termination::kFailure;
  std::string message;  // NLopt's status
  int evaluations = 0;
};

// Every joint needs finite velocity and acceleration limits (and uses its position limits when finite).
ExcitationResult design_excitation(const Robot& robot, const ExcitationOptions& options);

}  // namespace trajan
