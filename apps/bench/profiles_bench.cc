// Generator speed. Targets (issue 2): 1-joint rest-to-rest double-S solve <= 0.3 us; 6-joint time-synchronised
// double-S solve <= 2.5 us. Inputs vary per iteration so that no branch is predicted for free.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "trajan/profiles/cubic_spline.h"
#include "trajan/profiles/double_s.h"
#include "trajan/profiles/lfpb_via_points.h"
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

}  // namespace
