// Trajectory evaluation speed. Target (issue 2): sampling a 6-joint 10 s trajectory at 1 kHz, position to jerk, at
// >= 50 million joint-samples per second (items_per_second below).

#include <benchmark/benchmark.h>

#include <random>

#include "trajan/profiles/quintic_spline.h"

namespace {

using namespace trajan;

// A 6-joint quintic spline through 21 random knots over 10 s (degree 5: the most expensive profile to evaluate).
PiecewisePolynomial ten_second_trajectory() {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> t;
  Eigen::MatrixXd q(21, 6);
  for (int k = 0; k < 21; ++k) {
    t.push_back(0.5 * k);
    for (int i = 0; i < 6; ++i) q(k, i) = u(rng);
  }
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  return quintic_spline(t, q, SplineEnds::kClamped, zero, zero, zero, zero);
}

void BM_Sample_6Joint_10s_1kHz(benchmark::State& state) {
  const PiecewisePolynomial p = ten_second_trajectory();
  std::int64_t joint_samples = 0;
  for (auto _ : state) {
    const TrajectorySamples s = p.sample(1000.0);
    joint_samples += s.t.size() * 6;
    benchmark::DoNotOptimize(s.derivative[3].data());
  }
  state.SetItemsProcessed(joint_samples);
}
BENCHMARK(BM_Sample_6Joint_10s_1kHz)->Unit(benchmark::kMicrosecond);

void BM_ExactPeaks_6Joint_10s(benchmark::State& state) {
  const PiecewisePolynomial p = ten_second_trajectory();
  for (auto _ : state) {
    for (int order = 1; order <= 3; ++order) benchmark::DoNotOptimize(p.peak_abs(order));
  }
}
BENCHMARK(BM_ExactPeaks_6Joint_10s)->Unit(benchmark::kMicrosecond);

}  // namespace
