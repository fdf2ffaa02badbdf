#pragma once

// Log CSV (DESIGN.md: t, q1..qn, tau1..taun required; qd, qdd, qdes, ... optional), torque CSV, and the reading of
// a trajectory CSV back into a trajectory for simulation and inverse dynamics.

#include <string>
#include <vector>

#include "trajan/core/piecewise_polynomial.h"
#include "trajan/io/trajectory_csv.h"
#include "trajan/simulate/simulator.h"

namespace trajan::io {

// t,q1..qn,qd1..qdn,qdd1..qddn,tau1..taun,qdes1..qdesn,e1..en (e = qdes - q); with an environment also
// fx,fy,fz (contact force on the tool), fdx,fdy,fdz (its desired value), distance (from the plane), force_error,
// free_error (SimulationLog), and on a rigid plane lambda
std::string log_csv(const SimulationLog& log);

// t,tau1..taun
std::string torque_csv(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& tau);

// The joint columns q1..qn (n from the header, or `joints` when given), qd and qdd as required, checked: time
// strictly increasing, every value finite. Throws InvalidInput naming the file, line and column.
struct JointSamples {
  std::vector<double> t;
  Eigen::MatrixXd q, qd, qdd;  // rows: samples; qd, qdd empty when absent and not required
};
JointSamples read_joint_samples(const CsvTable& table, bool need_velocity, bool need_acceleration);

// The samples joined by quintic Hermite segments (matching q, qd, qdd at every sample: exact for the piecewise
// quintic trajectories trajan writes, and C2 for any other), or cubic Hermite when there is no qdd.
PiecewisePolynomial interpolate_samples(const JointSamples& samples);

}  // namespace trajan::io
