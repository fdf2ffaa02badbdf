#include "trajan/optimise/min_time.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/core/segment_builder.h"
#include "trajan/optimise/block_hessian.h"
#include "trajan/optimise/second_order.h"
#include "trajan/profiles/cruise_motion.h"
#include "trajan/profiles/jerk_limited_motion.h"
#include "trajan/profiles/synchronised_motion.h"

namespace trajan::optimise {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One part of a joint's move over a segment, in the phase durations: a pulse of acceleration of sign sigma from the
// part's initial acceleration a_s back to zero (ramp u1 at sigma J, hold w1, ramp back), then a pulse of the other
// sign from zero to zero (u2, w2). sigma = sign(a_s), so the acceleration is zero exactly between the pulses and at
// the end: the velocity's extrema are at those instants, where the NLP bounds it, and |a| <= A is a bound on u.
template <typename S>
struct Part {
  std::array<ConstantJerkPhase<S>, 6> phases;
  S velocity_between;  // velocity after the first pulse [/s]
  S velocity_end;      // [/s]
  S displacement;      // [rad | m]
  S duration;          // [s]
};

double pulse_sign(double a_start) { return a_start >= 0.0 ? 1.0 : -1.0; }

// Appends constant-jerk phases to a one-joint builder, starting exactly from `state` (position, velocity,
// acceleration: each segment restarts on its waypoint), none past `end`; the phases sum to the segment's duration
// only within rounding or the solver's tolerance, so a shortfall is padded and every joint ends together.
template <typename Phases>
void append_phases(SegmentBuilder& builder, const Phases& phases, std::array<double, 3> state, double end) {
  auto& [q, v, a] = state;
  for (const ConstantJerkPhase<double>& phase : phases) {
    const double d = std::min(phase.duration, end - builder.end_time());
    if (d <= 0.0) continue;
    builder.add_constant_jerk(d, q, v, a, phase.jerk);
    advance(q, v, a, d, phase.jerk);
  }
  if (builder.end_time() < end) builder.add(end - builder.end_time(), {q, v, a / 2.0});
}

template <typename S>
Part<S> integrate_part(const S& v_start, double a_start, const S* pulses, double J) {
  const double sigma = pulse_sign(a_start);
  Part<S> part;
  part.phases = {{{pulses[0], S(sigma * J)},
                  {pulses[1], S(0.0)},
                  {pulses[0] + std::abs(a_start) / J, S(-sigma * J)},
                  {pulses[2], S(-sigma * J)},
                  {pulses[3], S(0.0)},
                  {pulses[2], S(sigma * J)}}};
  S p(0.0), v = v_start, a(a_start), duration(0.0);
  for (int m = 0; m < 6; ++m) {
    const ConstantJerkPhase<S>& phase = part.phases[static_cast<std::size_t>(m)];
    advance(p, v, a, phase.duration, phase.jerk);
    duration += phase.duration;
    if (m == 2) part.velocity_between = v;
  }
  part.velocity_end = v;
  part.displacement = p;
  part.duration = duration;
  return part;
}

// The pulse durations (u1, w1, u2, w2) of the fastest velocity change `change`, which starts at acceleration a_s.
std::array<double, 4> pulses_of(const VelocityChange& change, double a_start, double J) {
  const double s = change.phases[2].jerk > 0.0 ? -1.0 : 1.0;  // the last ramp runs at -s J
  const double alpha = change.phases[2].duration * J, hold = change.phases[1].duration;
  if (s == pulse_sign(a_start)) return {std::max(0.0, (alpha - std::abs(a_start)) / J), hold, 0.0, 0.0};
  return {0.0, 0.0, alpha / J, hold};
}

constexpr int kPartVariables = 4;
constexpr int kMoveVariables = 2 * kPartVariables + 1;  // start part, cruise time, end part
constexpr int kMoveSlots = 3 + kMoveVariables;           // T_k, v_k, v_k+1, then the move's own variables
constexpr int kCruiseSlot = 7;            // slot of the cruise time among the move's slots
constexpr double kRegularisation = 1e-3;  // relative to the longest seed segment: see MinTimeNlp::objective

// The transcription: variables T_k, the via velocities, and per segment and joint the nine phase variables
// (start part, cruise time, end part, the end part written for the mirrored move y(s) = -q(T - s), which starts at
// (v_k+1, -a_k+1)). Constraints per segment and joint: three equalities (velocity continuity across the cruise,
// displacement, duration = T_k) and three velocity bounds at the zero-acceleration instants.
class MinTimeNlp final : public Nlp {
 public:
  MinTimeNlp(const Problem& problem, const WaypointStates& seed)
      : p_(problem), n_(problem.num_joints()), segments_(static_cast<int>(problem.waypoints.size()) - 1) {
    start_ = seed_point(seed);
    regularisation_ = kRegularisation / std::max(1e-9, start_.head(segments_).maxCoeff());
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        const std::array<int, kMoveSlots> cols = columns(k, i);
        for (int r = 0; r < kRowsPerMove; ++r) {
          for (int c : cols) {
            if (c >= 0) structure_.push_back({row(k, i) + r, c});
          }
        }
        hessian_.add_block(cols);  // the move's 12 x 12 block; blocks overlap in T_k and the via velocities
      }
    }
    // Tool speed at via points: |J v|^2 <= limit^2, one row each over the via's velocities (a block of its own, in
    // the first n slots of a 12-slot block).
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const int w = p_.optimise.via_speed_limits[r].waypoint;
      std::array<int, kMoveSlots> cols;
      cols.fill(-1);
      for (int i = 0; i < n_; ++i) {
        structure_.push_back({num_move_rows() + static_cast<int>(r), velocity_index(w, i)});
        if (i < kMoveSlots) cols[static_cast<std::size_t>(i)] = velocity_index(w, i);
      }
      hessian_.add_block(cols);
    }
  }

  std::vector<std::pair<int, int>> hessian_structure() const override { return hessian_.structure(); }

  Eigen::VectorXd hessian_values(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda) const override {
    std::vector<Eigen::Matrix<double, kMoveSlots, kMoveSlots>> blocks(
        static_cast<std::size_t>(segments_ * n_) + p_.optimise.via_speed_limits.size());
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        Eigen::Matrix<double, kMoveSlots, kMoveSlots>& block = blocks[static_cast<std::size_t>(k * n_ + i)];
        block = move_hessian(x, k, i, lambda.segment(row(k, i), kRowsPerMove));
        // The objective's regularisation: each phase variable belongs to one move.
        for (int a = 3; a < kMoveSlots; ++a) {
          if (a != kCruiseSlot) block(a, a) += 2.0 * regularisation_ * sigma;
        }
      }
    }
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const Eigen::MatrixXd& J = p_.optimise.via_speed_limits[r].jacobian;
      Eigen::Matrix<double, kMoveSlots, kMoveSlots>& block = blocks[static_cast<std::size_t>(segments_ * n_) + r];
      block.setZero();
      const int m = std::min(n_, kMoveSlots);
      block.topLeftCorner(m, m) =
          2.0 * lambda[num_move_rows() + static_cast<int>(r)] * (J.transpose() * J).topLeftCorner(m, m);
    }
    return hessian_.values(blocks);
  }

  int num_variables() const override { return move_index(segments_, 0); }
  int num_constraints() const override {
    return num_move_rows() + static_cast<int>(p_.optimise.via_speed_limits.size());
  }

  void variable_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo = Eigen::VectorXd::Zero(num_variables());
    hi = Eigen::VectorXd::Constant(num_variables(), kInfinity);
    const std::vector<double> times = p_.times();
    for (int k = 0; k < segments_; ++k) {
      if (p_.has_times()) {
        lo[k] = hi[k] = times[static_cast<std::size_t>(k) + 1] - times[static_cast<std::size_t>(k)];
      } else if (static_cast<std::size_t>(k) < p_.optimise.min_segment_durations.size()) {
        lo[k] = p_.optimise.min_segment_durations[static_cast<std::size_t>(k)];
      }
    }
    for (int w = 1; w < segments_; ++w) {
      const Waypoint& via = p_.waypoints[static_cast<std::size_t>(w)];
      for (int i = 0; i < n_; ++i) {
        const int v = velocity_index(w, i);
        lo[v] = via.qd ? (*via.qd)[i] : -p_.limits.velocity[i];
        hi[v] = via.qd ? (*via.qd)[i] : p_.limits.velocity[i];
      }
    }
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        const double A = p_.limits.acceleration[i], J = p_.limits.jerk[i];
        const int m = move_index(k, i);
        // Pulse peaks |a_s| + J u1 <= A and J u2 <= A, for both parts.
        for (int part = 0; part < 2; ++part) {
          const int base = m + part * (kPartVariables + 1);
          hi[base] = (A - std::abs(part_acceleration(k, i, part))) / J;
          hi[base + 2] = A / J;
        }
      }
    }
  }

  void constraint_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo = Eigen::VectorXd::Zero(num_constraints());
    hi = Eigen::VectorXd::Zero(num_constraints());
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const double limit = p_.optimise.via_speed_limits[r].limit;
      hi[num_move_rows() + static_cast<int>(r)] = limit * limit;
    }
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        for (int r = 3; r < kRowsPerMove; ++r) {
          lo[row(k, i) + r] = -p_.limits.velocity[i];
          hi[row(k, i) + r] = p_.limits.velocity[i];
        }
      }
    }
  }

  Eigen::VectorXd initial_point() const override { return start_; }

  // sum_k T_k + epsilon |pulse durations|^2: the regularisation gives the joints that are not the slowest of their
  // segment, whose phases are otherwise free along a whole family of feasible profiles, one profile: the smallest
  // pulses, the rest of the time spent cruising (the cruise time is not penalised, or a long segment would be filled
  // with back-and-forth pulses). That keeps the Newton steps well defined, and it does not move the optimum of the
  // critical joints, whose phases sit at bounds and active constraints (the single-joint optimum agrees with the
  // closed form to 1e-6 relative in the tests).
  double objective(const Eigen::VectorXd& x) const override {
    double pulses = 0.0;
    for (int m = move_index(0, 0); m < num_variables(); ++m) pulses += regularised(m) ? x[m] * x[m] : 0.0;
    return x.head(segments_).sum() + regularisation_ * pulses;
  }
  Eigen::VectorXd objective_gradient(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(num_variables());
    g.head(segments_).setOnes();
    for (int m = move_index(0, 0); m < num_variables(); ++m) g[m] = regularised(m) ? 2.0 * regularisation_ * x[m] : 0.0;
    return g;
  }

  Eigen::VectorXd constraints(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd g(num_constraints());
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        const std::array<double, kRowsPerMove> rows = move_rows<double>(x, k, i);
        for (int r = 0; r < kRowsPerMove; ++r) g[row(k, i) + r] = rows[static_cast<std::size_t>(r)];
      }
    }
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      g[num_move_rows() + static_cast<int>(r)] =
          (p_.optimise.via_speed_limits[r].jacobian * via_velocity(x, r)).squaredNorm();
    }
    return g;
  }

  std::vector<std::pair<int, int>> jacobian_structure() const override { return structure_; }

  Eigen::VectorXd jacobian_values(const Eigen::VectorXd& x) const override {
    Eigen::VectorXd values(static_cast<Eigen::Index>(structure_.size()));
    int nz = 0;
    for (int k = 0; k < segments_; ++k) {
      for (int i = 0; i < n_; ++i) {
        const std::array<ceres::Jet<double, kMoveSlots>, kRowsPerMove> rows =
            move_rows<ceres::Jet<double, kMoveSlots>>(x, k, i);
        const std::array<int, kMoveSlots> cols = columns(k, i);
        for (int r = 0; r < kRowsPerMove; ++r) {
          for (int s = 0; s < kMoveSlots; ++s) {
            if (cols[static_cast<std::size_t>(s)] >= 0) values[nz++] = rows[static_cast<std::size_t>(r)].v[s];
          }
        }
      }
    }
    for (std::size_t r = 0; r < p_.optimise.via_speed_limits.size(); ++r) {
      const Eigen::MatrixXd& J = p_.optimise.via_speed_limits[r].jacobian;
      const Eigen::VectorXd gradient = 2.0 * J.transpose() * (J * via_velocity(x, r));
      for (int i = 0; i < n_; ++i) values[nz++] = gradient[i];
    }
    return values;
  }

  // The durations T_k and via velocities of x as waypoint states (unpack_states), the via accelerations zero.
  WaypointStates states(const Eigen::VectorXd& x) const {
    Eigen::VectorXd packed = Eigen::VectorXd::Zero(num_state_variables(p_));
    packed.head(segments_) = x.head(segments_);
    for (int w = 1; w < segments_; ++w) {
      for (int i = 0; i < n_; ++i) packed[via_state_index(segments_, n_, w, i)] = x[velocity_index(w, i)];
    }
    return unpack_states(p_, packed);
  }

  // The trajectory of the variables: each segment starts exactly on its waypoint and state and runs its phases.
  PiecewisePolynomial trajectory(const Eigen::VectorXd& x) const {
    std::vector<PiecewisePolynomial> joints;
    for (int i = 0; i < n_; ++i) {
      SegmentBuilder builder(0.0);
      double end = 0.0;
      for (int k = 0; k < segments_; ++k) {
        const std::array<double, kMoveSlots> s = slots<double>(x, k, i);
        const Part<double> start = integrate_part(s[1], part_acceleration(k, i, 0), &s[3], p_.limits.jerk[i]);
        const Part<double> finish = integrate_part(s[2], part_acceleration(k, i, 1), &s[8], p_.limits.jerk[i]);
        std::vector<ConstantJerkPhase<double>> phases(start.phases.begin(), start.phases.end());
        phases.push_back({s[7], 0.0});
        phases.insert(phases.end(), finish.phases.rbegin(), finish.phases.rend());
        end += x[k];
        append_phases(builder, phases,
                      {p_.waypoints[static_cast<std::size_t>(k)].q[i], s[1], part_acceleration(k, i, 0)}, end);
      }
      joints.push_back(builder.build());
    }
    return PiecewisePolynomial::stack(joints);
  }

 private:
  static constexpr int kRowsPerMove = 6;

  int velocity_index(int waypoint, int joint) const { return segments_ + (waypoint - 1) * n_ + joint; }
  int move_index(int k, int i) const { return segments_ + (segments_ - 1) * n_ + (k * n_ + i) * kMoveVariables; }
  int row(int k, int i) const { return (k * n_ + i) * kRowsPerMove; }
  int num_move_rows() const { return segments_ * n_ * kRowsPerMove; }
  Eigen::VectorXd via_velocity(const Eigen::VectorXd& x, std::size_t r) const {
    const int w = p_.optimise.via_speed_limits[r].waypoint;
    Eigen::VectorXd v(n_);
    for (int i = 0; i < n_; ++i) v[i] = x[velocity_index(w, i)];
    return v;
  }
  // Every phase variable but the cruise time (the fifth of each move's nine).
  bool regularised(int variable) const {
    return (variable - move_index(0, 0)) % kMoveVariables != kCruiseSlot - 3;
  }

  // The part's initial acceleration: the start's for the first segment, the goal's (mirrored: -a) for the end part
  // of the last; zero at via points, which the transcription passes at zero acceleration.
  double part_acceleration(int k, int i, int part) const {
    if (part == 0) return k == 0 ? p_.start_acceleration()[i] : 0.0;
    return k + 1 == segments_ ? -p_.goal_acceleration()[i] : 0.0;
  }

  std::array<int, kMoveSlots> columns(int k, int i) const {
    std::array<int, kMoveSlots> cols;
    cols[0] = k;
    cols[1] = k > 0 ? velocity_index(k, i) : -1;
    cols[2] = k + 1 < segments_ ? velocity_index(k + 1, i) : -1;
    for (int m = 0; m < kMoveVariables; ++m) cols[static_cast<std::size_t>(3 + m)] = move_index(k, i) + m;
    return cols;
  }

  // The slot values (T_k, v_k, v_k+1, move variables); as Jets, each slot is its own direction.
  template <typename S>
  std::array<S, kMoveSlots> slots(const Eigen::VectorXd& x, int k, int i) const {
    const std::array<int, kMoveSlots> cols = columns(k, i);
    std::array<S, kMoveSlots> s;
    for (int m = 0; m < kMoveSlots; ++m) {
      const int c = cols[static_cast<std::size_t>(m)];
      double value;
      if (c >= 0) {
        value = x[c];
      } else {
        value = m == 1 ? p_.start_velocity()[i] : p_.goal_velocity()[i];
      }
      if constexpr (std::is_same_v<S, double>) {
        s[static_cast<std::size_t>(m)] = value;
      } else {
        s[static_cast<std::size_t>(m)] = S(value, m);
      }
    }
    return s;
  }

  template <typename S>
  std::array<S, kRowsPerMove> move_rows(const Eigen::VectorXd& x, int k, int i) const {
    const std::array<S, kMoveSlots> s = slots<S>(x, k, i);
    const double J = p_.limits.jerk[i];
    const Part<S> start = integrate_part(s[1], part_acceleration(k, i, 0), &s[3], J);
    const Part<S> finish = integrate_part(s[2], part_acceleration(k, i, 1), &s[8], J);
    const double h =
        p_.waypoints[static_cast<std::size_t>(k) + 1].q[i] - p_.waypoints[static_cast<std::size_t>(k)].q[i];
    const S& cruise_time = s[7];
    return {start.velocity_end - finish.velocity_end,
            start.displacement + start.velocity_end * cruise_time + finish.displacement - h,
            start.duration + cruise_time + finish.duration - s[0],
            start.velocity_between, start.velocity_end, finish.velocity_between};
  }

  // sum_r lambda_r d2(row r) of one move. Each part depends on five slots only (its start velocity and four
  // pulse durations), and the durations enter the duration row linearly, so the block is assembled from two 5 x 5
  // part Hessians and the cross term of start.velocity_end * cruise_time in the displacement row.
  Eigen::Matrix<double, kMoveSlots, kMoveSlots> move_hessian(const Eigen::VectorXd& x, int k, int i,
                                                             const Eigen::VectorXd& lambda) const {
    using Local = SecondOrder<5>;
    const std::array<double, kMoveSlots> s = slots<double>(x, k, i);
    const double J = p_.limits.jerk[i];
    const auto part = [&](int velocity_slot, int first_pulse_slot, int which) {
      const Local v(s[static_cast<std::size_t>(velocity_slot)], 0);
      Local pulses[4];
      for (int q = 0; q < 4; ++q) pulses[q] = Local(s[static_cast<std::size_t>(first_pulse_slot + q)], 1 + q);
      return integrate_part(v, part_acceleration(k, i, which), pulses, J);
    };
    const Part<Local> start = part(1, 3, 0), finish = part(2, 8, 1);
    const double cruise_time = s[7];
    const Eigen::Matrix<double, 5, 5> h_start =
        lambda[0] * start.velocity_end.hessian +
        lambda[1] * (start.displacement.hessian + cruise_time * start.velocity_end.hessian) +
        lambda[3] * start.velocity_between.hessian + lambda[4] * start.velocity_end.hessian;
    const Eigen::Matrix<double, 5, 5> h_finish = -lambda[0] * finish.velocity_end.hessian +
                                                 lambda[1] * finish.displacement.hessian +
                                                 lambda[5] * finish.velocity_between.hessian;
    constexpr int kStart[5] = {1, 3, 4, 5, 6}, kFinish[5] = {2, 8, 9, 10, 11};
    Eigen::Matrix<double, kMoveSlots, kMoveSlots> block = Eigen::Matrix<double, kMoveSlots, kMoveSlots>::Zero();
    for (int a = 0; a < 5; ++a) {
      for (int b = 0; b < 5; ++b) {
        block(kStart[a], kStart[b]) += h_start(a, b);
        block(kFinish[a], kFinish[b]) += h_finish(a, b);
      }
      block(kStart[a], 7) += lambda[1] * start.velocity_end.gradient[a];
      block(7, kStart[a]) += lambda[1] * start.velocity_end.gradient[a];
    }
    return block;
  }

  // The seed's durations (raised to what its states need) and via velocities, with every joint's move in the cruise
  // family of profiles/jerk_limited_motion.h: fastest for the segment's slowest joint, slowed for the others.
  Eigen::VectorXd seed_point(const WaypointStates& seed) const {
    WaypointStates states = seed;
    states.acceleration.setZero();
    states.acceleration.row(0) = p_.start_acceleration().transpose();
    states.acceleration.row(segments_) = p_.goal_acceleration().transpose();
    Eigen::VectorXd lo, hi;
    variable_bounds(lo, hi);
    for (int w = 1; w < segments_; ++w) {
      for (int i = 0; i < n_; ++i) {
        states.velocity(w, i) = std::clamp(states.velocity(w, i), lo[velocity_index(w, i)], hi[velocity_index(w, i)]);
      }
    }
    Eigen::VectorXd x = Eigen::VectorXd::Zero(num_variables());
    for (int k = 0; k < segments_; ++k) {
      double T = std::max(states.durations[static_cast<std::size_t>(k)], lo[k]);
      std::vector<CruiseMotion> fastest;
      for (int i = 0; i < n_; ++i) {
        fastest.push_back(fastest_cruise(from(states, k, i), to(states, k, i), joint_motion_limits(p_, i)));
        if (!p_.has_times()) T = std::max(T, fastest.back().duration());
      }
      x[k] = T;
      for (int i = 0; i < n_; ++i) {
        if (k > 0) x[velocity_index(k, i)] = states.velocity(k, i);
        const std::optional<CruiseMotion> move = cruise_of_duration(
            from(states, k, i), to(states, k, i), joint_motion_limits(p_, i), T, fastest[static_cast<std::size_t>(i)].cruise_velocity);
        if (!move) continue;  // the solver starts from an infeasible point for this joint
        const double J = p_.limits.jerk[i];
        const std::array<double, 4> start = pulses_of(move->start, from(states, k, i).acceleration, J);
        const std::array<double, 4> finish = pulses_of(move->end, -to(states, k, i).acceleration, J);
        const int m = move_index(k, i);
        for (int q = 0; q < 4; ++q) {
          x[m + q] = start[static_cast<std::size_t>(q)];
          x[m + 5 + q] = finish[static_cast<std::size_t>(q)];
        }
        x[m + 4] = move->cruise_time;
      }
    }
    return x.cwiseMax(lo).cwiseMin(hi);
  }

  double step(int k, int i) const {
    return p_.waypoints[static_cast<std::size_t>(k) + 1].q[i] - p_.waypoints[static_cast<std::size_t>(k)].q[i];
  }
  // Segment k's boundary states of joint i, from position 0 to its step.
  static MotionState from(const WaypointStates& s, int k, int i) { return {0.0, s.velocity(k, i), s.acceleration(k, i)}; }
  MotionState to(const WaypointStates& s, int k, int i) const {
    return {step(k, i), s.velocity(k + 1, i), s.acceleration(k + 1, i)};
  }

  const Problem& p_;
  int n_, segments_;
  Eigen::VectorXd start_;
  double regularisation_ = 0.0;  // [1/s]
  std::vector<std::pair<int, int>> structure_;
  BlockHessian<kMoveSlots> hessian_;  // one block per move, in (k, i) order
};

std::string joint_message(const char* what, int waypoint, int joint, double value) {
  std::ostringstream m;
  m << "waypoints[" << waypoint << "]." << what << "[" << joint << "] (joint " << joint + 1 << ") = " << value;
  return m.str();
}

}  // namespace

void check_jerk_limited_problem(const Problem& problem) {
  problem.validate();
  const int n = problem.num_joints();
  for (int i = 0; i < n; ++i) {
    const double limits[3] = {problem.limits.velocity[i], problem.limits.acceleration[i], problem.limits.jerk[i]};
    const char* names[3] = {"velocity", "acceleration", "jerk"};
    for (int q = 0; q < 3; ++q) {
      if (!std::isfinite(limits[q])) {
        std::ostringstream m;
        m << "limits." << names[q] << "[" << i << "] (joint " << i + 1
          << ") is not given: the minimum-time optimisation needs every velocity, acceleration and jerk limit";
        throw InvalidInput(m.str());
      }
    }
  }
  for (const OptimiseSpec::ViaSpeedLimit& v : problem.optimise.via_speed_limits) {
    if (v.waypoint < 1 || v.waypoint + 1 >= static_cast<int>(problem.waypoints.size()) || v.jacobian.rows() != 3 ||
        v.jacobian.cols() != n || n > 12 || !(v.limit > 0.0)) {
      throw InvalidInput(
          "a tool speed limit at waypoints[" + std::to_string(v.waypoint) +
          "] needs an interior via point, a 3 x joints Jacobian (at most 12 joints) and a positive limit");
    }
  }
  // A segment that need not move takes no time: there is no break to pass its second waypoint at.
  const auto at_rest = [](const Waypoint& w) {
    return (!w.qd || w.qd->isZero(0.0)) && (!w.qdd || w.qdd->isZero(0.0));
  };
  for (std::size_t k = 1; k < problem.waypoints.size() && !problem.has_times(); ++k) {
    const Waypoint &before = problem.waypoints[k - 1], &w = problem.waypoints[k];
    if (w.q == before.q && at_rest(before) && at_rest(w)) {
      throw InvalidInput("waypoints[" + std::to_string(k) + "] repeats waypoints[" + std::to_string(k - 1) +
                         "], neither with a nonzero velocity or acceleration: the segment between them can take no "
                         "time; remove the repeat, or give the waypoints times (t) for a dwell");
    }
  }
  for (std::size_t k = 0; k < problem.waypoints.size(); ++k) {
    const Waypoint& w = problem.waypoints[k];
    const int index = static_cast<int>(k);
    const bool via = k > 0 && k + 1 < problem.waypoints.size();
    for (int i = 0; i < n; ++i) {
      if (via && w.qdd && (*w.qdd)[i] != 0.0) {
        throw InvalidInput(joint_message("qdd", index, i, (*w.qdd)[i]) +
                           ": the minimum-time transcription passes via points at zero acceleration; leave qdd out");
      }
      const double V = problem.limits.velocity[i], A = problem.limits.acceleration[i], J = problem.limits.jerk[i];
      const double v = w.qd ? (*w.qd)[i] : 0.0, a = w.qdd ? (*w.qdd)[i] : 0.0;
      if (std::abs(v) > V) {
        throw InvalidInput(joint_message("qd", index, i, v) + " exceeds the velocity limit " + std::to_string(V));
      }
      if (std::abs(a) > A) {
        throw InvalidInput(joint_message("qdd", index, i, a) + " exceeds the acceleration limit " +
                           std::to_string(A));
      }
      // The velocity keeps moving in a's direction while the jerk brings a to zero, by a|a| / (2J) at least,
      // after the waypoint (unless it is the goal) and, looking back, before it (unless it is the start).
      for (const double ahead : {1.0, -1.0}) {
        if ((ahead > 0.0 && k + 1 == problem.waypoints.size()) || (ahead < 0.0 && k == 0)) continue;
        const double overshoot = velocity_overshoot(v, ahead * a, J);
        if (std::abs(overshoot) <= V * (1.0 + 1e-12)) continue;
        std::ostringstream m;
        m << joint_message("qdd", index, i, a) << " with qd = " << v << " forces a velocity of " << overshoot
          << " (qd +- qdd |qdd| / (2 jmax)) beyond the velocity limit " << V;
        throw InvalidInput(m.str());
      }
    }
  }
}

std::unique_ptr<Nlp> min_time_nlp(const Problem& problem, const WaypointStates& seed) {
  return std::make_unique<MinTimeNlp>(problem, seed);
}

PiecewisePolynomial min_time_trajectory(const Nlp& nlp, const Eigen::VectorXd& x) {
  return dynamic_cast<const MinTimeNlp&>(nlp).trajectory(x);
}

WaypointStates min_time_states(const Nlp& nlp, const Eigen::VectorXd& x) {
  return dynamic_cast<const MinTimeNlp&>(nlp).states(x);
}

WaypointStates stopping_states(const Problem& problem) {
  const int n = problem.num_joints(), segments = static_cast<int>(problem.waypoints.size()) - 1;
  WaypointStates s{std::vector<double>(static_cast<std::size_t>(segments), 0.0),
                   Eigen::MatrixXd::Zero(segments + 1, n), Eigen::MatrixXd::Zero(segments + 1, n)};
  for (int w = 0; w <= segments; ++w) {
    const Waypoint& wp = problem.waypoints[static_cast<std::size_t>(w)];
    if (wp.qd) s.velocity.row(w) = wp.qd->transpose();
    if (wp.qdd) s.acceleration.row(w) = wp.qdd->transpose();
  }
  const std::vector<double> times = problem.times();
  for (int k = 0; k < segments; ++k) {
    double& T = s.durations[static_cast<std::size_t>(k)];
    if (problem.has_times()) {
      T = times[static_cast<std::size_t>(k) + 1] - times[static_cast<std::size_t>(k)];
      continue;
    }
    for (int i = 0; i < n; ++i) {
      const double h = problem.waypoints[static_cast<std::size_t>(k) + 1].q[i] -
                       problem.waypoints[static_cast<std::size_t>(k)].q[i];
      const JointMotion m = time_optimal_motion({0.0, s.velocity(k, i), s.acceleration(k, i)},
                                                {h, s.velocity(k + 1, i), s.acceleration(k + 1, i)},
                                                joint_motion_limits(problem, i));
      T = std::max(T, m.duration());
    }
  }
  return s;
}

PiecewisePolynomial jerk_limited_trajectory(const Problem& problem, const WaypointStates& states) {
  const int n = problem.num_joints(), segments = static_cast<int>(problem.waypoints.size()) - 1;
  std::optional<PiecewisePolynomial> trajectory;
  for (int k = 0; k < segments; ++k) {
    std::vector<MotionState> from, to;
    std::vector<MotionLimits> limits;
    for (int i = 0; i < n; ++i) {
      const double q0 = problem.waypoints[static_cast<std::size_t>(k)].q[i];
      from.push_back({q0, states.velocity(k, i), states.acceleration(k, i)});
      to.push_back({problem.waypoints[static_cast<std::size_t>(k) + 1].q[i], states.velocity(k + 1, i),
                    states.acceleration(k + 1, i)});
      limits.push_back(joint_motion_limits(problem, i));
    }
    // The segment's time-synchronised jerk-limited motion (profiles/synchronised_motion.h) of the segment's
    // duration, raised to the slowest joint's optimum; a longer one (past a blocked interval) would change the
    // states' timing.
    std::vector<JointTiming> timing;
    double T = states.durations[static_cast<std::size_t>(k)];
    for (int i = 0; i < n; ++i) {
      timing.push_back(plan_joint_motion(from[i], to[i], limits[i]));
      T = std::max(T, timing.back().fastest.duration());
    }
    const SynchronisedMotion motion =
        synchronise_planned_motions(from, to, limits, std::move(timing), {.minimum_duration = T});
    if (problem.has_times() && motion.duration > T * (1.0 + 1e-9)) {
      std::ostringstream m;
      m << "segment " << k << " (waypoints[" << k << "] to [" << k + 1 << "]): no jerk-limited motion of every joint "
        << "takes exactly " << T << " s (the first common duration is " << motion.duration << " s)";
      throw InvalidInput(m.str());
    }
    PiecewisePolynomial segment = motion_polynomial(motion);
    trajectory = trajectory ? trajectory->followed_by(segment) : segment;
  }
  return *trajectory;
}

}  // namespace trajan::optimise
