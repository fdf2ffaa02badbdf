#include "trajan/lie/so3_trajectory.h"

#include <Eigen/Dense>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/lie/so3.h"
#include "trajan/profiles/cubic.h"

namespace trajan {
namespace {

void check_rotation(const Eigen::Matrix3d& R, std::size_t k) {
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (!(error < 1e-9) || !(R.determinant() > 0.0)) {
    std::ostringstream m;
    m << "orientation " << k << " is not a rotation matrix (|R^T R - I| = " << error << ", det = " << R.determinant()
      << ")";
    throw InvalidInput(m.str());
  }
}

}  // namespace

So3Trajectory So3Trajectory::cubic(const std::vector<double>& times, const std::vector<Eigen::Matrix3d>& rotations,
                                   const std::vector<Eigen::Vector3d>& omega) {
  if (rotations.size() < 2 || times.size() != rotations.size() || omega.size() != rotations.size()) {
    throw InvalidInput("an SO(3) trajectory needs at least two orientations, each with a time and a velocity");
  }
  for (std::size_t k = 0; k < rotations.size(); ++k) check_rotation(rotations[k], k);
  const std::size_t segments = rotations.size() - 1;
  std::vector<double> coefficients;
  for (std::size_t k = 0; k < segments; ++k) {
    const double T = times[k + 1] - times[k];
    if (!(T > 0.0)) {
      std::ostringstream m;
      m << "orientation times must increase: t[" << k + 1 << "] = " << times[k + 1] << " after " << times[k];
      throw InvalidInput(m.str());
    }
    const Eigen::Vector3d r1 = so3::log(rotations[k].transpose() * rotations[k + 1]);
    const Eigen::Vector3d rdot1 = so3::right_jacobian_inverse(r1) * omega[k + 1];
    for (int i = 0; i < 3; ++i) {
      const auto c = cubic_coefficients(0.0, r1[i], omega[k][i], rdot1[i], T);
      coefficients.insert(coefficients.end(), c.begin(), c.end());
    }
  }
  std::vector<Eigen::Matrix3d> starts(rotations.begin(), rotations.end() - 1);
  return So3Trajectory(std::move(starts), PiecewisePolynomial(times, 3, 3, std::move(coefficients)));
}

So3Trajectory So3Trajectory::cubic_through(const std::vector<double>& times,
                                           const std::vector<Eigen::Matrix3d>& rotations,
                                           const Eigen::Vector3d& omega_start, const Eigen::Vector3d& omega_end) {
  std::vector<Eigen::Vector3d> omega(rotations.size(), Eigen::Vector3d::Zero());
  omega.front() = omega_start;
  omega.back() = omega_end;
  for (std::size_t k = 1; k + 1 < rotations.size(); ++k) {
    const Eigen::Vector3d before = so3::log(rotations[k - 1].transpose() * rotations[k]) / (times[k] - times[k - 1]);
    const Eigen::Vector3d after = so3::log(rotations[k].transpose() * rotations[k + 1]) / (times[k + 1] - times[k]);
    omega[k] = 0.5 * (before + after);
  }
  return cubic(times, rotations, omega);
}

Eigen::Matrix3d So3Trajectory::rotation(double t) const {
  const int k = r_.segment_index(t);
  return segment_start_[k] * so3::exp(r_.derivative_on_segment(k, t, 0));
}

Eigen::Vector3d So3Trajectory::body_velocity(double t) const {
  const int k = r_.segment_index(t);
  return so3::right_jacobian(r_.derivative_on_segment(k, t, 0)) * r_.derivative_on_segment(k, t, 1);
}

Eigen::Vector3d So3Trajectory::body_acceleration(double t) const {
  const int k = r_.segment_index(t);
  const Eigen::Vector3d r = r_.derivative_on_segment(k, t, 0), rdot = r_.derivative_on_segment(k, t, 1);
  return so3::right_jacobian(r) * r_.derivative_on_segment(k, t, 2) + so3::right_jacobian_derivative(r, rdot) * rdot;
}

}  // namespace trajan
