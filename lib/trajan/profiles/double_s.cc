#include "trajan/profiles/double_s.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>
#include <utility>

#include "trajan/core/error.h"
#include "trajan/core/joint_limits.h"
#include "trajan/core/segment_builder.h"

namespace trajan {
namespace {

// Phase times in the frame where q1 >= q0 (B&M §3.4 assumes it; (3.31) maps the general case onto it).
struct Phases {
  double Ta, Tv, Td, Tj1, Tj2;
};

void check_input(const DoubleSInput& in) {
  if (!(in.vmax > 0.0)) throw InvalidInput(not_positive_message("velocity limit", 0, in.vmax));
  if (!(in.amax > 0.0)) throw InvalidInput(not_positive_message("acceleration limit", 0, in.amax));
  if (!(in.jmax > 0.0)) throw InvalidInput(not_positive_message("jerk limit", 0, in.jmax));
  if (!std::isfinite(in.vmax) || !std::isfinite(in.amax) || !std::isfinite(in.jmax)) {
    std::ostringstream m;
    m << "double-S needs finite limits, got vmax = " << in.vmax << ", amax = " << in.amax << ", jmax = " << in.jmax;
    throw InvalidInput(m.str());
  }
  if (!(in.amax_reduction > 0.0 && in.amax_reduction < 1.0)) {
    std::ostringstream m;
    m << "double-S amax_reduction " << in.amax_reduction << " must lie in (0, 1)";
    throw InvalidInput(m.str());
  }
  for (const auto& [name, v] : {std::pair{"initial", in.v0}, std::pair{"final", in.v1}}) {
    if (std::abs(v) > in.vmax) {
      std::ostringstream m;
      m << "double-S " << name << " velocity " << v << " exceeds the velocity limit " << in.vmax;
      throw InvalidInput(m.str());
    }
  }
}

// Rest to rest with vmax out of reach: the closed forms of B&M §3.4.1 with v0 = v1 = 0, time-optimal.
Phases rest_to_rest_without_cruise(double h, double amax, double jmax) {
  const double tj = amax / jmax;
  // amax reached: h = vlim Ta with vlim = amax (Ta - tj), the positive root of amax Ta^2 - amax tj Ta - h = 0.
  const double ta = (tj + std::sqrt(tj * tj + 4.0 * h / amax)) / 2.0;
  if (ta >= 2.0 * tj) return {ta, 0.0, ta, tj, tj};
  // amax not reached: four jerk phases of equal length, h = 2 jmax Tj^3.
  const double t = std::cbrt(h / (2.0 * jmax));
  return {2.0 * t, 0.0, 2.0 * t, t, t};
}

// vmax out of reach with nonzero boundary velocities: B&M (3.25)-(3.28), shrinking amax while it is out of reach.
Phases without_cruise(double h, double v0, double v1, double amax, double jmax, double reduction) {
  for (int iteration = 0; iteration < 100000; ++iteration) {
    const double tj = amax / jmax;
    const double delta = std::pow(amax, 4) / (jmax * jmax) + 2.0 * (v0 * v0 + v1 * v1) +
                         amax * (4.0 * h - 2.0 * amax / jmax * (v0 + v1));
    const double ta = (amax * amax / jmax - 2.0 * v0 + std::sqrt(delta)) / (2.0 * amax);
    const double td = (amax * amax / jmax - 2.0 * v1 + std::sqrt(delta)) / (2.0 * amax);
    if (ta < 0.0) {
      // Deceleration only (3.28).
      const double tj2 = (jmax * h - std::sqrt(jmax * (jmax * h * h + (v1 + v0) * (v1 + v0) * (v1 - v0)))) /
                         (jmax * (v1 + v0));
      return {0.0, 0.0, 2.0 * h / (v1 + v0), 0.0, tj2};
    }
    if (td < 0.0) {
      // Acceleration only (3.27).
      const double tj1 = (jmax * h - std::sqrt(jmax * (jmax * h * h - (v1 + v0) * (v1 + v0) * (v1 - v0)))) /
                         (jmax * (v1 + v0));
      return {2.0 * h / (v1 + v0), 0.0, 0.0, tj1, 0.0};
    }
    if (ta >= 2.0 * tj && td >= 2.0 * tj) return {ta, 0.0, td, tj, tj};
    amax *= reduction;
  }
  throw InvalidInput("double-S: no phase durations found while reducing the acceleration limit");
}

}  // namespace

std::pair<double, double> fastest_velocity_change(double dv, double amax, double jmax) {
  if (dv * jmax < amax * amax) {
    const double tj = std::sqrt(dv / jmax);
    return {tj, 2.0 * tj};
  }
  return {amax / jmax, amax / jmax + dv / amax};
}

DoubleSProfile plan_double_s(const DoubleSInput& in) {
  check_input(in);
  const double sigma = (in.q1 >= in.q0) ? 1.0 : -1.0;
  const double h = sigma * (in.q1 - in.q0);
  const double v0 = sigma * in.v0;
  const double v1 = sigma * in.v1;
  const double vmax = in.vmax, amax = in.amax, jmax = in.jmax;
  if (v0 < 0.0 || v1 < 0.0) {
    std::ostringstream m;
    m << "double-S boundary velocities v0 = " << in.v0 << ", v1 = " << in.v1
      << " must be zero or along the displacement " << in.q1 - in.q0;
    throw InvalidInput(m.str());
  }

  // Feasibility (3.17): can the velocity change from v0 to v1 within h at all?
  const double tj_star = std::min(std::sqrt(std::abs(v1 - v0) / jmax), amax / jmax);
  const double needed = (tj_star < amax / jmax) ? tj_star * (v0 + v1)
                                                : 0.5 * (v0 + v1) * (tj_star + std::abs(v1 - v0) / amax);
  if (h < needed || (h == 0.0 && v0 + v1 == 0.0)) {
    std::ostringstream m;
    m << "no double-S from " << in.q0 << " to " << in.q1 << " with v0 = " << in.v0 << ", v1 = " << in.v1
      << ": the displacement " << h << " is shorter than the " << needed
      << " needed to change the velocity within amax = " << amax << ", jmax = " << jmax << " (B&M (3.17))";
    throw InvalidInput(m.str());
  }

  // Case 1, vmax reached (3.19)-(3.20): acceleration and deceleration phases from v0 and v1 up to vmax.
  Phases p{};
  std::tie(p.Tj1, p.Ta) = fastest_velocity_change(vmax - v0, amax, jmax);
  std::tie(p.Tj2, p.Td) = fastest_velocity_change(vmax - v1, amax, jmax);
  p.Tv = h / vmax - p.Ta / 2.0 * (1.0 + v0 / vmax) - p.Td / 2.0 * (1.0 + v1 / vmax);  // (3.25)
  if (p.Tv <= 0.0) {
    // Case 2, vmax not reached.
    p = (v0 == 0.0 && v1 == 0.0) ? rest_to_rest_without_cruise(h, amax, jmax)
                                 : without_cruise(h, v0, v1, amax, jmax, in.amax_reduction);
  }

  DoubleSProfile out;
  out.q0 = in.q0;
  out.q1 = in.q1;
  out.v0 = in.v0;
  out.v1 = in.v1;
  out.Ta = p.Ta;
  out.Tv = p.Tv;
  out.Td = p.Td;
  out.Tj1 = p.Tj1;
  out.Tj2 = p.Tj2;
  out.jerk = sigma * jmax;
  out.alima = sigma * jmax * p.Tj1;                    // (3.26)
  out.alimd = -sigma * jmax * p.Tj2;
  out.vlim = sigma * (v0 + (p.Ta - p.Tj1) * jmax * p.Tj1);
  return out;
}

PiecewisePolynomial double_s(const DoubleSProfile& p) {
  // Integrate the seven constant-jerk phases from (q0, v0, 0); the phase formulas of B&M (3.30a)-(3.30g)
  // (erratum 3 of the notes for the deceleration) are what this integrates to, and the tests check it against them.
  const double durations[7] = {p.Tj1, p.Ta - 2.0 * p.Tj1, p.Tj1, p.Tv, p.Tj2, p.Td - 2.0 * p.Tj2, p.Tj2};
  const double jerks[7] = {p.jerk, 0.0, -p.jerk, 0.0, -p.jerk, 0.0, p.jerk};
  SegmentBuilder b(0.0, 1e-12 * std::max(1.0, p.duration()));
  double q = p.q0, v = p.v0, a = 0.0;
  for (int phase = 0; phase < 7; ++phase) {
    const double T = durations[phase];
    if (!(T > 1e-12 * std::max(1.0, p.duration()))) continue;
    const double j = jerks[phase];
    b.add_constant_jerk(T, q, v, a, j);
    q += v * T + a * T * T / 2.0 + j * T * T * T / 6.0;
    v += a * T + j * T * T / 2.0;
    a += j * T;
  }
  return b.build();
}

}  // namespace trajan

namespace trajan {

SynchronisedDoubleS plan_synchronised_double_s(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                               const JointLimits& limits) {
  SynchronisedDoubleS plan;
  plan.joints.resize(static_cast<std::size_t>(q0.size()));
  for (int i = 0; i < q0.size(); ++i) {
    if (q0[i] == q1[i]) continue;
    try {
      plan.joints[i] = plan_double_s({.q0 = q0[i], .q1 = q1[i], .vmax = limits.velocity[i],
                                      .amax = limits.acceleration[i], .jmax = limits.jerk[i]});
    } catch (const InvalidInput& e) {
      std::ostringstream m;
      m << "joint " << i + 1 << ": " << e.what();
      throw InvalidInput(m.str());
    }
    plan.duration = std::max(plan.duration, plan.joints[i]->duration());
  }
  if (plan.duration == 0.0) throw InvalidInput("a synchronised move needs at least one joint that moves");
  return plan;
}

PiecewisePolynomial synchronised_double_s(const SynchronisedDoubleS& plan, const Eigen::VectorXd& q0) {
  std::vector<PiecewisePolynomial> joints;
  for (std::size_t i = 0; i < plan.joints.size(); ++i) {
    const auto& profile = plan.joints[i];
    joints.push_back(profile ? double_s(*profile).time_scaled(plan.duration / profile->duration())
                             : PiecewisePolynomial::constant(q0.segment(static_cast<int>(i), 1), 0.0, plan.duration));
  }
  return PiecewisePolynomial::stack(joints);
}

}  // namespace trajan
