// Generator speed. Targets (issue 2): 1-joint rest-to-rest double-S solve <= 0.3 us; 6-joint time-synchronised
// double-S solve <= 2.5 us. Issue 9's composite profiles have no stated targets; they are measured here. Inputs vary per iteration so that no branch is predicted for free.

#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "trajan/profiles/cubic_spline.h"
#include "trajan/profiles/double_s.h"
#include "trajan/profiles/double_s_via_points.h"
#include "trajan/profiles/jerk_limited_motion.h"
#include "trajan/profiles/synchronised_motion.h"
#include "trajan/profiles/lfpb_via_points.h"
#include "trajan/profiles/linear_circular.h"
#include "trajan/profiles/quintic_spline.h"

namespace {

using namespace trajan;

std::vector<DoubleSInput> random_double_s_inputs(std::size_t count) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> q(-3.0, 3.0), v(0.5, 3.0), a(1.0, 20.0), j(10.0, 200.0);
  std::vector<DoubleSInput> inputs;
  for (std::size_t k = 0; k < count; ++k) {
    inputs.push_back({.q0 = q(rng), .q1 = q(rng), .vmax = v(rng), .amax = a(rng), .jmax = j(rng)});
  }
  return inputs;
}

void BM_DoubleS_1Joint_RestToRest_Solve(benchmark::State& state) {
  const std::vector<DoubleSInput> inputs = random_double_s_inputs(1024);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(plan_double_s(inputs[k++ & 1023]));
  }
}
BENCHMARK(BM_DoubleS_1Joint_RestToRest_Solve);

void BM_DoubleS_1Joint_RestToRest_SolveAndBuild(benchmark::State& state) {
  const std::vector<DoubleSInput> inputs = random_double_s_inputs(1024);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(double_s(plan_double_s(inputs[k++ & 1023])));
  }
}
BENCHMARK(BM_DoubleS_1Joint_RestToRest_SolveAndBuild);

struct SixJointMove {
  Eigen::VectorXd q0, q1;
  JointLimits limits;
};

std::vector<SixJointMove> random_six_joint_moves(std::size_t count) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> q(-3.0, 3.0), v(0.5, 3.0), a(1.0, 20.0), j(10.0, 200.0);
  std::vector<SixJointMove> moves;
  for (std::size_t k = 0; k < count; ++k) {
    SixJointMove m{Eigen::VectorXd(6), Eigen::VectorXd(6), JointLimits::unlimited(6)};
    for (int i = 0; i < 6; ++i) {
      m.q0[i] = q(rng), m.q1[i] = q(rng);
      m.limits.velocity[i] = v(rng), m.limits.acceleration[i] = a(rng), m.limits.jerk[i] = j(rng);
    }
    moves.push_back(m);
  }
  return moves;
}

void BM_DoubleS_6Joint_Synchronised_Solve(benchmark::State& state) {
  const std::vector<SixJointMove> moves = random_six_joint_moves(256);
  std::size_t k = 0;
  for (auto _ : state) {
    const SixJointMove& m = moves[k++ & 255];
    benchmark::DoNotOptimize(plan_synchronised_double_s(m.q0, m.q1, m.limits));
  }
}
BENCHMARK(BM_DoubleS_6Joint_Synchronised_Solve);

void BM_DoubleS_6Joint_Synchronised_SolveAndBuild(benchmark::State& state) {
  const std::vector<SixJointMove> moves = random_six_joint_moves(256);
  std::size_t k = 0;
  for (auto _ : state) {
    const SixJointMove& m = moves[k++ & 255];
    benchmark::DoNotOptimize(synchronised_double_s(plan_synchronised_double_s(m.q0, m.q1, m.limits), m.q0));
  }
}
BENCHMARK(BM_DoubleS_6Joint_Synchronised_SolveAndBuild);

// Jerk-limited state to state (issue 15; targets 0.3 us for one joint, 3 us for 6 joints synchronised, 1 us to build
// the 6-joint piecewise polynomial): random start and goal states within the limits.
struct StateToState {
  MotionState from, to;
  MotionLimits limits;
};

std::vector<StateToState> random_state_to_state(std::size_t count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), v(0.5, 3.0), a(1.0, 20.0), j(10.0, 200.0);
  std::vector<StateToState> cases;
  while (cases.size() < count) {
    StateToState c{{}, {}, {v(rng), a(rng), j(rng)}};
    const double V = c.limits.velocity, A = c.limits.acceleration, J = c.limits.jerk;
    c.from = {3.0 * u(rng), V * u(rng), A * u(rng)};
    c.to = {3.0 * u(rng), V * u(rng), A * u(rng)};
    const double w0 = c.from.velocity + c.from.acceleration * std::abs(c.from.acceleration) / (2.0 * J);
    const double w1 = c.to.velocity - c.to.acceleration * std::abs(c.to.acceleration) / (2.0 * J);
    if (std::abs(w0) <= V && std::abs(w1) <= V) cases.push_back(c);
  }
  return cases;
}

void BM_JerkLimited_1Joint_StateToState_Solve(benchmark::State& state) {
  const std::vector<StateToState> cases = random_state_to_state(1024);
  std::size_t k = 0;
  for (auto _ : state) {
    const StateToState& c = cases[k++ & 1023];
    benchmark::DoNotOptimize(time_optimal_motion(c.from, c.to, c.limits));
  }
}
BENCHMARK(BM_JerkLimited_1Joint_StateToState_Solve);

struct SixJointStates {
  std::vector<MotionState> from, to;
  std::vector<MotionLimits> limits;
};

std::vector<SixJointStates> random_six_joint_states(std::size_t count) {
  const std::vector<StateToState> cases = random_state_to_state(6 * count);
  std::vector<SixJointStates> out(count);
  for (std::size_t k = 0; k < 6 * count; ++k) {
    out[k / 6].from.push_back(cases[k].from);
    out[k / 6].to.push_back(cases[k].to);
    out[k / 6].limits.push_back(cases[k].limits);
  }
  return out;
}

void BM_JerkLimited_6Joint_Synchronised_Solve(benchmark::State& state) {
  const std::vector<SixJointStates> cases = random_six_joint_states(256);
  std::size_t k = 0;
  for (auto _ : state) {
    const SixJointStates& c = cases[k++ & 255];
    benchmark::DoNotOptimize(synchronise_motions(c.from, c.to, c.limits));
  }
}
BENCHMARK(BM_JerkLimited_6Joint_Synchronised_Solve);

void BM_JerkLimited_6Joint_BuildPolynomial(benchmark::State& state) {
  const std::vector<SixJointStates> cases = random_six_joint_states(256);
  std::vector<SynchronisedMotion> motions;
  for (const SixJointStates& c : cases) motions.push_back(synchronise_motions(c.from, c.to, c.limits));
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(motion_polynomial(motions[k++ & 255]));
}
BENCHMARK(BM_JerkLimited_6Joint_BuildPolynomial);

// Splines through N knots for 6 joints: the sparse (block-)tridiagonal solve and the segment coefficients.
template <int kDerivatives>
void BM_Spline_6Joint(benchmark::State& state) {
  const int knots = static_cast<int>(state.range(0));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> t;
  for (int k = 0; k < knots; ++k) t.push_back(k * 0.5);
  Eigen::MatrixXd q(knots, 6);
  for (int k = 0; k < knots; ++k) {
    for (int i = 0; i < 6; ++i) q(k, i) = u(rng);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  for (auto _ : state) {
    if constexpr (kDerivatives == 1) {
      benchmark::DoNotOptimize(cubic_spline_continuous_acceleration(t, q, SplineEnds::kClamped, zero, zero));
    } else {
      benchmark::DoNotOptimize(quintic_spline(t, q, SplineEnds::kClamped, zero, zero, zero, zero));
    }
  }
}
BENCHMARK(BM_Spline_6Joint<1>)->Name("BM_CubicSpline_6Joint")->Arg(10)->Arg(100)->Arg(1000);
BENCHMARK(BM_Spline_6Joint<2>)->Name("BM_QuinticSpline_6Joint")->Arg(10)->Arg(100)->Arg(1000);

Eigen::MatrixXd random_waypoints(int points, int axes, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd q(points, axes);
  for (int k = 0; k < points; ++k) {
    for (int i = 0; i < axes; ++i) q(k, i) = u(rng);
  }
  return q;
}

// Double-S through N waypoints for 6 joints: the blend timing rounds, then the piecewise polynomial.
void BM_DoubleSViaPoints_6Joint(benchmark::State& state) {
  const Eigen::MatrixXd q = random_waypoints(static_cast<int>(state.range(0)), 6, 4);
  const JointLimits limits{Eigen::VectorXd::Constant(6, 1.5), Eigen::VectorXd::Constant(6, 5.0),
                           Eigen::VectorXd::Constant(6, 50.0)};
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(6);
  for (auto _ : state) {
    benchmark::DoNotOptimize(double_s_via_points(plan_double_s_via_points(q, limits, rest, rest), limits));
  }
}
BENCHMARK(BM_DoubleSViaPoints_6Joint)->Arg(4)->Arg(12)->Arg(52)->Unit(benchmark::kMicrosecond);

// Linear-circular through N points in R^3: the path, the speed profile, and sampling it at 1 kHz.
void BM_LinearCircular_3Axes(benchmark::State& state) {
  const Eigen::MatrixXd points = random_waypoints(static_cast<int>(state.range(0)), 3, 5);
  const JointLimits limits{Eigen::VectorXd::Constant(3, 0.5), Eigen::VectorXd::Constant(3, 2.0),
                           Eigen::VectorXd::Constant(3, std::numeric_limits<double>::infinity())};
  for (auto _ : state) {
    benchmark::DoNotOptimize(LinearCircularTrajectory(LinearCircularPath(points, {.radius = {}, .deviation = 0.02}),
                                                      limits));
  }
}
BENCHMARK(BM_LinearCircular_3Axes)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);

void BM_LinearCircular_Sample1kHz(benchmark::State& state) {
  const JointLimits limits{Eigen::VectorXd::Constant(3, 0.5), Eigen::VectorXd::Constant(3, 2.0),
                           Eigen::VectorXd::Constant(3, std::numeric_limits<double>::infinity())};
  const LinearCircularTrajectory t(LinearCircularPath(random_waypoints(10, 3, 5), {.radius = {}, .deviation = 0.02}),
                                   limits);
  for (auto _ : state) benchmark::DoNotOptimize(t.sample(1000.0));
  state.counters["samples"] = static_cast<double>(t.sample(1000.0).t.size());
}
BENCHMARK(BM_LinearCircular_Sample1kHz)->Unit(benchmark::kMicrosecond);

}  // namespace
