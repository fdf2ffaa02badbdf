#include "trajan/profiles/synchronise.h"

#include <algorithm>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {

PiecewisePolynomial synchronised_move(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                      const SingleJointProfile& profile, double duration) {
  const int joints = static_cast<int>(q0.size());
  std::vector<std::optional<PiecewisePolynomial>> own(joints);
  double slowest = 0.0;
  for (int i = 0; i < joints; ++i) {
    if (q1[i] == q0[i]) continue;
    try {
      own[i] = profile(i, q0[i], q1[i]);
    } catch (const InvalidInput& e) {
      std::ostringstream m;
      m << "joint " << i + 1 << ": " << e.what();
      throw InvalidInput(m.str());
    }
    slowest = std::max(slowest, own[i]->duration());
  }
  if (slowest == 0.0) throw InvalidInput("a synchronised move needs at least one joint that moves");
  const double T = std::max(slowest, duration);
  std::vector<PiecewisePolynomial> stretched;
  for (int i = 0; i < joints; ++i) {
    if (own[i]) {
      stretched.push_back(own[i]->time_scaled(T / own[i]->duration()));
    } else {
      stretched.push_back(PiecewisePolynomial::constant(Eigen::VectorXd::Constant(1, q0[i]), 0.0, T));
    }
  }
  return PiecewisePolynomial::stack(stretched);
}

PiecewisePolynomial stop_at_every_waypoint(const Eigen::MatrixXd& q, const SingleJointProfile& profile,
                                           const std::optional<std::vector<double>>& times) {
  std::optional<PiecewisePolynomial> result;
  for (int k = 0; k + 1 < q.rows(); ++k) {
    const Eigen::VectorXd from = q.row(k).transpose(), to = q.row(k + 1).transpose();
    if (from == to && !times) continue;
    const double due = times ? (*times)[k + 1] - (*times)[k] : 0.0;
    PiecewisePolynomial move = [&] {
      if (from == to) return PiecewisePolynomial::constant(from, 0.0, due);
      try {
        return synchronised_move(from, to, profile, due);
      } catch (const InvalidInput& e) {
        std::ostringstream m;
        m << "segment from waypoint " << k << " to " << k + 1 << ", " << e.what();
        throw InvalidInput(m.str());
      }
    }();
    if (times && move.duration() > due * (1.0 + 1e-12)) {
      std::ostringstream m;
      m << "waypoints[" << k + 1 << "].t = " << (*times)[k + 1] << " s is too early: the profile needs "
        << move.duration() << " s from waypoint " << k << ", so it can arrive at " << (*times)[k] + move.duration()
        << " s at the soonest";
      throw InvalidInput(m.str());
    }
    result = result ? result->followed_by(move) : move.shifted_to(times ? times->front() : 0.0);
  }
  if (!result) throw InvalidInput("every waypoint equals the start: there is no motion to generate");
  return *result;
}

}  // namespace trajan
