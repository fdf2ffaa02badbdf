#include "trajan/profiles/joint_motion.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "trajan/core/polynomial.h"

namespace trajan {

void JointMotion::append(double duration, double jerk) {
  if (!(duration > 0.0)) return;
  append_from(duration, end_.acceleration, jerk);
}

void JointMotion::append_from(double duration, double acceleration, double jerk) {
  if (!(duration > 0.0)) return;
  if (count_ == kMaxPhases) throw std::logic_error("JointMotion: more than kMaxPhases phases");
  MotionState start = end_;
  start.acceleration = acceleration;
  phases_[count_++] = {duration, jerk, start};
  end_ = advanced(start, duration, jerk);
  duration_ += duration;
}

void JointMotion::append_cruise(double duration, double velocity) {
  if (!(duration > 0.0)) return;
  end_.velocity = velocity;
  append_from(duration, 0.0, 0.0);
}

MotionState JointMotion::state_at(double t) const {
  double begin = 0.0;
  for (int k = 0; k < count_; ++k) {
    const MotionPhase& p = phases_[k];
    if (t <= begin + p.duration || k + 1 == count_) {
      return advanced(p.start, std::clamp(t - begin, 0.0, p.duration), p.jerk);
    }
    begin += p.duration;
  }
  return end_;
}

PositionExtrema JointMotion::position_extrema() const {
  PositionExtrema e{start_.position, 0.0, start_.position, 0.0};
  const auto note = [&e](double q, double t) {
    if (q < e.min) e = {q, t, e.max, e.max_time};
    if (q > e.max) e = {e.min, e.min_time, q, t};
  };
  double begin = 0.0;
  for (int k = 0; k < count_; ++k) {
    const MotionPhase& p = phases_[k];
    const std::array<double, 3> velocity{p.start.velocity, p.start.acceleration, p.jerk / 2.0};
    for (const double r : polynomial::real_roots(velocity, 0.0, p.duration)) {
      note(advanced(p.start, r, p.jerk).position, begin + r);
    }
    begin += p.duration;
    note(advanced(p.start, p.duration, p.jerk).position, begin);
  }
  return e;
}

std::optional<double> JointMotion::first_time_at(double q) const {
  if (start_.position == q) return 0.0;
  double begin = 0.0;
  for (int k = 0; k < count_; ++k) {
    const MotionPhase& p = phases_[k];
    const std::array<double, 4> offset{p.start.position - q, p.start.velocity, p.start.acceleration / 2.0,
                                       p.jerk / 6.0};
    const std::vector<double> roots = polynomial::real_roots(offset, 0.0, p.duration);
    if (!roots.empty()) return begin + roots.front();
    begin += p.duration;
  }
  return std::nullopt;
}

}  // namespace trajan
