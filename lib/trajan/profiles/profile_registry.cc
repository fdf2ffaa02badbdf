#include "trajan/profiles/profile_registry.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "trajan/core/error.h"
#include "trajan/profiles/bang_bang.h"
#include "trajan/profiles/cubic_spline.h"
#include "trajan/profiles/double_s.h"
#include "trajan/profiles/double_s_via_points.h"
#include "trajan/profiles/lfpb.h"
#include "trajan/profiles/lfpb_via_points.h"
#include "trajan/profiles/linear_quintic.h"
#include "trajan/profiles/quintic_spline.h"
#include "trajan/profiles/synchronise.h"
#include "trajan/profiles/synchronised_motion.h"
#include "trajan/profiles/time_allocation.h"
#include "trajan/profiles/trapezoid.h"

namespace trajan {
namespace {

// What a profile can honour of the problem: a profile that decides a quantity itself must not silently drop one
// the user gave.
enum class Field { kQd, kQdd };
const char* field_name(Field f) { return f == Field::kQd ? "qd" : "qdd"; }
const std::optional<Eigen::VectorXd>& field_of(const Waypoint& w, Field f) { return f == Field::kQd ? w.qd : w.qdd; }

void reject_given_at_via_points(const Problem& p, Field f, const std::string& profile) {
  for (std::size_t k = 1; k + 1 < p.waypoints.size(); ++k) {
    if (field_of(p.waypoints[k], f)) {
      std::ostringstream m;
      m << "waypoints[" << k << "]." << field_name(f) << " is given, but profile " << profile
        << " chooses via-point " << field_name(f) << " itself";
      throw InvalidInput(m.str());
    }
  }
}

void reject_nonzero_at_ends(const Problem& p, Field f, const std::string& profile) {
  for (std::size_t k : {std::size_t{0}, p.waypoints.size() - 1}) {
    const auto& value = field_of(p.waypoints[k], f);
    if (value && !value->isZero()) {
      std::ostringstream m;
      m << "waypoints[" << k << "]." << field_name(f) << " is nonzero, but profile " << profile
        << " starts and ends at rest" << (f == Field::kQd ? "" : " with zero acceleration");
      throw InvalidInput(m.str());
    }
  }
}

// Everything a rest-to-rest, stop-at-every-waypoint profile needs: nothing given beyond positions and times.
void require_rest_at_every_waypoint(const Problem& p, const std::string& profile) {
  for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
    for (Field f : {Field::kQd, Field::kQdd}) {
      const auto& value = field_of(p.waypoints[k], f);
      if (value && !value->isZero()) {
        std::ostringstream m;
        m << "waypoints[" << k << "]." << field_name(f) << " is nonzero, but profile " << profile
          << " stops at every waypoint";
        throw InvalidInput(m.str());
      }
    }
  }
}

std::optional<std::vector<double>> times_if_given(const Problem& p) {
  return p.has_times() ? std::optional(p.times()) : std::nullopt;
}

PiecewisePolynomial generate_bang_bang(const Problem& p) {
  require_rest_at_every_waypoint(p, "bang-bang");
  return stop_at_every_waypoint(
      p.positions(), [&](int i, double a, double b) { return bang_bang(a, b, p.limits.acceleration[i]); },
      times_if_given(p));
}

PiecewisePolynomial generate_trapezoid(const Problem& p) {
  require_rest_at_every_waypoint(p, "trapezoid");
  return stop_at_every_waypoint(
      p.positions(),
      [&](int i, double a, double b) { return trapezoid(a, b, p.limits.velocity[i], p.limits.acceleration[i]); },
      times_if_given(p));
}

PiecewisePolynomial generate_double_s_stop(const Problem& p, const std::string& profile) {
  const auto plan = [&](int i, double a, double b, double v0, double v1) {
    return double_s(plan_double_s({.q0 = a, .q1 = b, .v0 = v0, .v1 = v1, .vmax = p.limits.velocity[i],
                                   .amax = p.limits.acceleration[i], .jmax = p.limits.jerk[i]}));
  };
  reject_nonzero_at_ends(p, Field::kQdd, profile);
  // State to state (nonzero boundary velocities) is the book's algorithm for a single joint and a single move; time
  // scaling would change the velocities, so joints cannot be synchronised that way.
  const bool moving_ends = !p.start_velocity().isZero() || !p.goal_velocity().isZero();
  if (moving_ends && p.waypoints.size() == 2 && p.num_joints() == 1 && !p.has_times()) {
    return plan(0, p.waypoints[0].q[0], p.waypoints[1].q[0], p.start_velocity()[0], p.goal_velocity()[0]);
  }
  if (moving_ends) {
    throw InvalidInput(profile +
                       " with nonzero start or goal velocity is supported for one joint, one move and no times; for "
                       "several joints use via points with profile double-s, or the optimiser");
  }
  require_rest_at_every_waypoint(p, profile);
  return stop_at_every_waypoint(
      p.positions(), [&](int i, double a, double b) { return plan(i, a, b, 0.0, 0.0); }, times_if_given(p));
}

// double-s between two waypoints: the time-optimal jerk-limited motion of every joint from its start state (q, qd,
// qdd) to its goal state, time-synchronised (jerk_limited_motion.h); with waypoint times, of exactly that duration.
PiecewisePolynomial generate_double_s_motion(const Problem& p) {
  const int n = p.num_joints();
  const Eigen::VectorXd v0 = p.start_velocity(), a0 = p.start_acceleration(), v1 = p.goal_velocity(),
                        a1 = p.goal_acceleration();
  std::vector<MotionState> from, to;
  std::vector<MotionLimits> limits;
  for (int i = 0; i < n; ++i) {
    from.push_back({p.waypoints[0].q[i], v0[i], a0[i]});
    to.push_back({p.waypoints[1].q[i], v1[i], a1[i]});
    limits.push_back({p.limits.velocity[i], p.limits.acceleration[i], p.limits.jerk[i]});
  }
  SynchronisationOptions options;
  const double start = p.has_times() ? p.times()[0] : 0.0;
  if (p.has_times()) options.minimum_duration = p.times()[1] - start;
  const SynchronisedMotion motion = synchronise_motions(from, to, limits, options);
  if (p.has_times() && motion.duration > options.minimum_duration * (1.0 + 1e-12)) {
    std::ostringstream m;
    m << "waypoints[1].t = " << p.times()[1] << " cannot be kept by profile double-s: the joints need at least "
      << motion.duration << " s from waypoints[0].t = " << start << " (the fastest motion, or the first duration "
      << "after a blocked interval)";
    throw InvalidInput(m.str());
  }
  return motion_polynomial(motion).shifted_to(start);
}

// double-s: the state-to-state motion between two waypoints; through via points, lines with double-S blends.
PiecewisePolynomial generate_double_s(const Problem& p) {
  if (p.waypoints.size() == 2) return generate_double_s_motion(p);
  if (p.has_times()) {
    throw InvalidInput(
        "profile double-s through via points chooses its own times from the limits; remove the waypoint times, or "
        "use double-s-stop (stops at each via point at its time) or lfpb / linear-quintic (lines over timed via "
        "points)");
  }
  reject_nonzero_at_ends(p, Field::kQdd, "double-s");
  reject_given_at_via_points(p, Field::kQd, "double-s");
  reject_given_at_via_points(p, Field::kQdd, "double-s");
  return double_s_via_points(
      plan_double_s_via_points(p.positions(), p.limits, p.start_velocity(), p.goal_velocity()), p.limits);
}

Eigen::VectorXd blend_accelerations(const Problem& p, const char* profile) {
  if (p.blend_acceleration) return *p.blend_acceleration;
  for (int i = 0; i < p.num_joints(); ++i) {
    if (std::isinf(p.limits.acceleration[i])) {
      std::ostringstream m;
      m << "profile " << profile << " needs blend_acceleration or a finite acceleration limit for joint " << i + 1;
      throw InvalidInput(m.str());
    }
  }
  return p.limits.acceleration;
}

// The linear-with-blends profiles over the waypoint times, joint by joint: `one_joint(i, times, q)` for each,
// errors prefixed with the joint.
PiecewisePolynomial timed_blends(const Problem& p, const char* profile,
                                 const std::function<PiecewisePolynomial(int, const std::vector<double>&,
                                                                         const std::vector<double>&)>& one_joint) {
  if (!p.has_times()) {
    throw InvalidInput(std::string("profile ") + profile + " needs a time t on every waypoint (the travel durations)");
  }
  require_rest_at_every_waypoint(p, profile);
  const std::vector<double> t = p.times();
  const Eigen::MatrixXd q = p.positions();
  std::vector<PiecewisePolynomial> joints;
  for (int i = 0; i < p.num_joints(); ++i) {
    try {
      const Eigen::VectorXd column = q.col(i);
      joints.push_back(one_joint(i, t, std::vector<double>(column.begin(), column.end())));
    } catch (const InvalidInput& e) {
      std::ostringstream m;
      m << "joint " << i + 1 << ": " << e.what();
      throw InvalidInput(m.str());
    }
  }
  return PiecewisePolynomial::stack(joints);
}

// Lines with every blend of the problem's blend.duration, in the given shape.
PiecewisePolynomial blends_of_given_duration(const Problem& p, const char* profile, BlendShape shape) {
  return timed_blends(p, profile, [&](int, const std::vector<double>& t, const std::vector<double>& q) {
    return lines_and_blends_of_duration(t, q, *p.blend_duration, shape);
  });
}

PiecewisePolynomial generate_lfpb(const Problem& p) {
  if (p.blend_duration) return blends_of_given_duration(p, "lfpb", BlendShape::kParabolic);
  const Eigen::VectorXd ab = blend_accelerations(p, "lfpb");
  return timed_blends(p, "lfpb", [&](int i, const std::vector<double>& t, const std::vector<double>& q) {
    return q.size() == 2 ? lfpb(q[0], q[1], t[1] - t[0], ab[i], t[0]) : lfpb_via_points(t, q, ab[i]);
  });
}

// Linear with quintic blends: LFPB's plan, acceleration continuous; blend_acceleration is the peak |qdd|, or every
// blend takes blend_duration.
PiecewisePolynomial generate_linear_quintic(const Problem& p) {
  if (p.blend_duration) return blends_of_given_duration(p, "linear-quintic", BlendShape::kQuintic);
  const Eigen::VectorXd peak = blend_accelerations(p, "linear-quintic");
  return timed_blends(p, "linear-quintic", [&](int i, const std::vector<double>& t, const std::vector<double>& q) {
    return linear_quintic_blends(t, q, peak[i]);
  });
}

// Splines: at the given times, or at allocated times and then scaled to the tightest limit when the ends are at rest
// (scaling would change nonzero boundary velocities and accelerations, so those keep the allocated times).
PiecewisePolynomial timed_spline(const Problem& p,
                                 const std::function<PiecewisePolynomial(const std::vector<double>&)>& spline) {
  if (p.has_times()) return spline(p.times());
  const PiecewisePolynomial allocated = spline(allocate_times(p.positions(), p.limits));
  const bool at_rest = p.start_velocity().isZero() && p.goal_velocity().isZero() &&
                       p.start_acceleration().isZero() && p.goal_acceleration().isZero();
  return at_rest ? fit_to_limits(allocated, p.limits) : allocated;
}

PiecewisePolynomial generate_cubic(const Problem& p, SplineEnds ends, const std::string& name) {
  reject_given_at_via_points(p, Field::kQd, name);
  reject_given_at_via_points(p, Field::kQdd, name);
  reject_nonzero_at_ends(p, Field::kQdd, name);
  if (ends != SplineEnds::kClamped) {
    for (std::size_t k : {std::size_t{0}, p.waypoints.size() - 1}) {
      if (p.waypoints[k].qd) {
        std::ostringstream m;
        m << "waypoints[" << k << "].qd is given, but profile " << name << " chooses the end velocities itself";
        throw InvalidInput(m.str());
      }
    }
  }
  return timed_spline(p, [&](const std::vector<double>& t) {
    return cubic_spline_continuous_acceleration(t, p.positions(), ends, p.start_velocity(), p.goal_velocity());
  });
}

PiecewisePolynomial generate_cubic_heuristic(const Problem& p) {
  reject_given_at_via_points(p, Field::kQd, "cubic-heuristic");
  reject_given_at_via_points(p, Field::kQdd, "cubic-heuristic");
  reject_nonzero_at_ends(p, Field::kQdd, "cubic-heuristic");
  return timed_spline(p, [&](const std::vector<double>& t) {
    return cubic_spline_heuristic(t, p.positions(), p.start_velocity(), p.goal_velocity());
  });
}

PiecewisePolynomial generate_cubic_given_velocities(const Problem& p) {
  reject_given_at_via_points(p, Field::kQdd, "cubic-via-velocities");
  reject_nonzero_at_ends(p, Field::kQdd, "cubic-via-velocities");
  Eigen::MatrixXd v(static_cast<int>(p.waypoints.size()), p.num_joints());
  for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
    const Waypoint& w = p.waypoints[k];
    const bool end = (k == 0 || k + 1 == p.waypoints.size());
    if (!w.qd && !end) {
      std::ostringstream m;
      m << "waypoints[" << k << "].qd is missing: profile cubic-via-velocities needs a velocity at every via point";
      throw InvalidInput(m.str());
    }
    v.row(static_cast<int>(k)) = w.qd ? Eigen::RowVectorXd(w.qd->transpose()) : Eigen::RowVectorXd::Zero(p.num_joints());
  }
  return timed_spline(p, [&](const std::vector<double>& t) {
    return cubic_spline_given_velocities(t, p.positions(), v);
  });
}

PiecewisePolynomial generate_quintic(const Problem& p) {
  reject_given_at_via_points(p, Field::kQd, "quintic");
  reject_given_at_via_points(p, Field::kQdd, "quintic");
  return timed_spline(p, [&](const std::vector<double>& t) {
    return quintic_spline(t, p.positions(), SplineEnds::kClamped, p.start_velocity(), p.start_acceleration(),
                          p.goal_velocity(), p.goal_acceleration());
  });
}

}  // namespace

const std::vector<ProfileInfo>& joint_profiles() {
  static const std::vector<ProfileInfo> profiles = {
      {"bang-bang", "minimum time under the acceleration limit only, stopping at every waypoint", generate_bang_bang},
      {"trapezoid", "minimum-time LFPB (trapezoidal velocity) under velocity and acceleration limits, stopping at "
                    "every waypoint", generate_trapezoid},
      {"lfpb", "linear with parabolic blends over the waypoint times, through via points (5.1.1)-(5.1.7); blend "
               "acceleration from blend_acceleration or the acceleration limit", generate_lfpb, false},
      {"linear-quintic", "linear with quintic blends (5-1-5): LFPB's lines, acceleration continuous; peak |qdd| = "
                         "blend_acceleration or the acceleration limit", generate_linear_quintic, false},
      {"double-s", "jerk-limited, time-optimal from any start state (qd, qdd) to any goal state, joints "
                   "time-synchronised; through via points lines with double-S blends (3-2-3-1-3-2-3) that pass near "
                   "them without stopping",
       generate_double_s, false},
      {"double-s-book", "the textbook double-S (Biagiotti & Melchiorri 3.4): rest to rest, or one joint with boundary "
                        "velocities by the book's algorithm (not time-optimal there: B&M Ex 3.11 1.9384 s)",
       [](const Problem& p) { return generate_double_s_stop(p, "double-s-book"); }},
      {"double-s-stop", "double-S moves stopping at every waypoint (at its time when times are given)",
       [](const Problem& p) { return generate_double_s_stop(p, "double-s-stop"); }},
      {"cubic", "cubic spline with continuous acceleration (approach 3), clamped end velocities",
       [](const Problem& p) { return generate_cubic(p, SplineEnds::kClamped, "cubic"); }},
      {"cubic-natural", "cubic spline with continuous acceleration, zero acceleration at both ends",
       [](const Problem& p) { return generate_cubic(p, SplineEnds::kNatural, "cubic-natural"); }, true, false},
      {"cubic-periodic", "cubic spline with continuous acceleration, periodic (goal = start)",
       [](const Problem& p) { return generate_cubic(p, SplineEnds::kPeriodic, "cubic-periodic"); }, true, false},
      {"cubic-heuristic", "multipoint cubic with heuristic via velocities (approach 2)", generate_cubic_heuristic},
      {"cubic-via-velocities", "multipoint cubic with the via velocities qd given (approach 1)",
       generate_cubic_given_velocities},
      {"quintic", "quintic (spline continuous to the 4th derivative through via points), clamped velocity and "
                  "acceleration", generate_quintic},
  };
  return profiles;
}

const ProfileInfo& find_profile(const std::string& name) {
  for (const ProfileInfo& p : joint_profiles()) {
    if (p.name == name) return p;
  }
  if (name == "linear-circular") {
    throw InvalidInput("profile linear-circular has circular arcs, not polynomials: trajan generate and compare make "
                       "it (optimise takes the polynomial profiles; its path-min-time follows the lines and arcs)");
  }
  std::ostringstream m;
  m << "unknown profile '" << name << "'; known profiles:";
  for (const ProfileInfo& p : joint_profiles()) m << " " << p.name;
  throw InvalidInput(m.str());
}

namespace {

[[noreturn]] void generator_bug(const std::string& profile, const std::string& what) {
  throw std::logic_error("profile " + profile + " produced a trajectory that " + what + " (a bug in trajan)");
}

// Equal within rounding at the scale of what the trajectory moves through: evaluating a polynomial segment loses
// digits relative to the size of its terms, not of the value at hand (a joint sweeping 1,500 rad on a long segment
// and coming back to 0.02 rad; found by fuzzing).
constexpr double kCloseTolerance = 1e-9;
bool close_to(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& scale) {
  return ((a - b).array().abs() <=
          kCloseTolerance * (1.0 + scale.array().max(a.array().abs().max(b.array().abs()))))
      .all();
}

void verify(const Problem& p, const ProfileInfo& info, const PiecewisePolynomial& traj) {
  const auto at_end = [&](double t, int order) {
    return traj.derivative_on_segment(t == traj.start_time() ? 0 : traj.num_segments() - 1, t, order);
  };
  const int n = p.num_joints();
  Eigen::VectorXd position_scale(n), velocity_scale(n);
  const std::vector<PeakValue> peak_q = traj.peak_abs(0), peak_v = traj.peak_abs(1), peak_a = traj.peak_abs(2);
  // A velocity is known to the acceleration times the rounding of the break times: a 79,653 s trapezoid under
  // |a| = 136 ended at 1.06e-9 rad/s. That margin widens its scale.
  for (int i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    position_scale[i] = peak_q[u].value;
    velocity_scale[i] = peak_v[u].value + traj.break_rounding() * peak_a[u].value / kCloseTolerance;
  }
  const Eigen::VectorXd time_scale = Eigen::VectorXd::Constant(1, std::abs(traj.end_time()));
  const auto same_time = [&](double a, double b) {
    return close_to(Eigen::VectorXd::Constant(1, a), Eigen::VectorXd::Constant(1, b), time_scale);
  };
  if (!close_to(at_end(traj.start_time(), 0), p.waypoints.front().q, position_scale)) {
    generator_bug(info.name, "misses the start");
  }
  if (!close_to(at_end(traj.end_time(), 0), p.waypoints.back().q, position_scale)) {
    generator_bug(info.name, "misses the goal");
  }
  if (info.keeps_end_velocities && (!close_to(at_end(traj.start_time(), 1), p.start_velocity(), velocity_scale) ||
                                    !close_to(at_end(traj.end_time(), 1), p.goal_velocity(), velocity_scale))) {
    generator_bug(info.name, "misses a boundary velocity");
  }
  if (p.has_times() && (!same_time(traj.start_time(), p.times().front()) ||
                        !same_time(traj.end_time(), p.times().back()))) {
    generator_bug(info.name, "does not keep the waypoint times");
  }
  if (!info.passes_via_points) return;
  for (std::size_t k = 1; k + 1 < p.waypoints.size(); ++k) {
    bool found = false;
    for (int b = 0; b <= traj.num_segments() && !found; ++b) {
      const double t = traj.breaks()[static_cast<std::size_t>(b)];
      found = close_to(traj.value(t), p.waypoints[k].q, position_scale) && (!p.has_times() || same_time(t, p.times()[k]));
    }
    if (!found) generator_bug(info.name, "misses via point " + std::to_string(k));
  }
}

}  // namespace

PiecewisePolynomial generate(const Problem& problem) {
  problem.validate();
  const ProfileInfo& info = find_profile(problem.profile);

  PiecewisePolynomial trajectory = info.generate(problem);
  verify(problem, info, trajectory);
  return trajectory;
}

}  // namespace trajan
