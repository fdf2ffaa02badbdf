#include "trajan/profiles/problem.h"

#include <cmath>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {
namespace {

Eigen::VectorXd or_zero(const std::optional<Eigen::VectorXd>& v, int n) {
  return v ? *v : Eigen::VectorXd::Zero(n);
}

void check_vector(const Eigen::VectorXd& v, int n, int waypoint, const char* field) {
  if (v.size() != n) {
    std::ostringstream m;
    m << "waypoints[" << waypoint << "]." << field << " has " << v.size() << " entries; the problem has " << n
      << " joints (waypoints[0].q)";
    throw InvalidInput(m.str());
  }
  // Beyond any real joint (160,000 turns, or 1,000 km): refused, since positions there keep no useful digits (a
  // fuzzed 1e30 deg via point made the generators' goal checks fail on rounding).
  constexpr double kLargest = 1e6;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(v[i]) || std::abs(v[i]) > kLargest) {
      std::ostringstream m;
      m << "waypoints[" << waypoint << "]." << field << "[" << i << "] (joint " << i + 1 << ") is " << v[i]
        << ": must be finite and within +-" << kLargest << " (SI units)";
      throw InvalidInput(m.str());
    }
  }
}

}  // namespace

Eigen::VectorXd Problem::start_velocity() const { return or_zero(waypoints.front().qd, num_joints()); }
Eigen::VectorXd Problem::goal_velocity() const { return or_zero(waypoints.back().qd, num_joints()); }
Eigen::VectorXd Problem::start_acceleration() const { return or_zero(waypoints.front().qdd, num_joints()); }
Eigen::VectorXd Problem::goal_acceleration() const { return or_zero(waypoints.back().qdd, num_joints()); }

std::vector<double> Problem::times() const {
  std::vector<double> t;
  for (const Waypoint& w : waypoints) t.push_back(w.t.value_or(0.0));
  return t;
}

Eigen::MatrixXd Problem::positions() const {
  Eigen::MatrixXd q(static_cast<int>(waypoints.size()), num_joints());
  for (std::size_t k = 0; k < waypoints.size(); ++k) q.row(static_cast<int>(k)) = waypoints[k].q.transpose();
  return q;
}

void Problem::validate() const {
  if (waypoints.size() < 2) {
    std::ostringstream m;
    m << "waypoints has " << waypoints.size() << " entries: a problem needs a start and a goal";
    throw InvalidInput(m.str());
  }
  // Bounds far above real problems, so that a generated or corrupted file is refused before the generators and the
  // NLP allocate for it (issue 8).
  constexpr std::size_t kMaxWaypoints = 100'000;
  constexpr int kMaxJoints = 64;
  if (waypoints.size() > kMaxWaypoints) {
    std::ostringstream m;
    m << "waypoints has " << waypoints.size() << " entries, more than the " << kMaxWaypoints << " trajan takes";
    throw InvalidInput(m.str());
  }
  const int n = num_joints();
  if (n < 1) throw InvalidInput("waypoints[0].q is empty: a problem needs at least one joint");
  if (n > kMaxJoints) {
    std::ostringstream m;
    m << "waypoints[0].q has " << n << " joints, more than the " << kMaxJoints << " trajan takes";
    throw InvalidInput(m.str());
  }
  limits.validate(n);
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const Waypoint& w = waypoints[k];
    const int index = static_cast<int>(k);
    check_vector(w.q, n, index, "q");
    if (w.qd) check_vector(*w.qd, n, index, "qd");
    if (w.qdd) check_vector(*w.qdd, n, index, "qdd");
    if (k > 0 && w.t.has_value() != waypoints[1].t.has_value()) {
      std::ostringstream m;
      m << "waypoints[" << k << "] " << (w.t ? "has" : "has no") << " time t while waypoints[1] "
        << (waypoints[1].t ? "has one" : "has none") << ": give every waypoint after the first a time, or none";
      throw InvalidInput(m.str());
    }
    if (w.t && (!std::isfinite(*w.t) || std::abs(*w.t) > 1e9)) {
      std::ostringstream m;
      m << "waypoints[" << k << "].t is " << *w.t << ": must be finite and within +-1e9 s";
      throw InvalidInput(m.str());
    }
  }
  if (has_times()) {
    const std::vector<double> t = times();
    for (std::size_t k = 1; k < t.size(); ++k) {
      if (!(t[k] > t[k - 1])) {
        std::ostringstream m;
        m << "waypoints[" << k << "].t = " << t[k] << " must be later than waypoints[" << k - 1 << "].t = " << t[k - 1];
        throw InvalidInput(m.str());
      }
    }
  }
  if (!(sample_rate > 0.0) || !std::isfinite(sample_rate)) {
    std::ostringstream m;
    m << "sample_rate " << sample_rate << " Hz must be positive and finite";
    throw InvalidInput(m.str());
  }
  if (blend_acceleration && blend_duration) {
    throw InvalidInput("give blend_acceleration or blend.duration, not both: each fixes the blends");
  }
  if (blend_acceleration) {
    if (blend_acceleration->size() != n) {
      std::ostringstream m;
      m << "blend_acceleration has " << blend_acceleration->size() << " entries for " << n << " joints";
      throw InvalidInput(m.str());
    }
    for (int i = 0; i < n; ++i) {
      if (!((*blend_acceleration)[i] > 0.0) || !std::isfinite((*blend_acceleration)[i])) {
        throw InvalidInput(not_positive_message("blend_acceleration", i, (*blend_acceleration)[i]));
      }
    }
  }
}

}  // namespace trajan
