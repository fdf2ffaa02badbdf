// Identification speed. Targets (issue 16): a 6-joint log of 10,000 samples < 0.5 s; the 14,000-sample, 7-joint
// Panda fit (offsets, no armature) < 1 s. Mode 0 least squares, 1 Huber, 2 physically consistent.

#include <benchmark/benchmark.h>

#include <cmath>

#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/identify/identifier.h"
#include "trajan/io/robot_file.h"

namespace {

using namespace trajan;

// `samples` samples at 500 Hz of a multi-sine motion with its exact torques plus a little noise (so that the
// consistent fit has work to do, as on a real log).
IdentificationData multisine_log(const Robot& r, int samples) {
  const int n = r.num_joints();
  IdentificationData d{Eigen::MatrixXd(samples, n), Eigen::MatrixXd(samples, n), Eigen::MatrixXd(samples, n),
                       Eigen::MatrixXd(samples, n)};
  for (int s = 0; s < samples; ++s) {
    const double t = 0.002 * s;
    for (int i = 0; i < n; ++i) {
      double q = 0, qd = 0, qdd = 0;
      for (int k = 1; k <= 3; ++k) {
        const double w = 2 * M_PI * 0.1 * k * (1 + 0.13 * i), a = 0.6 / k, x = w * t + i + k;
        q += a * std::sin(x), qd += a * w * std::cos(x), qdd -= a * w * w * std::sin(x);
      }
      d.q(s, i) = q, d.qd(s, i) = qd, d.qdd(s, i) = qdd;
    }
    d.tau.row(s) = inverse_dynamics(r, d.q.row(s).transpose(), d.qd.row(s).transpose(), d.qdd.row(s).transpose()).transpose();
    for (int i = 0; i < n; ++i) d.tau(s, i) += 0.05 * std::sin(12345.678 * (s * n + i));  // deterministic noise
  }
  return d;
}

void run(benchmark::State& state, const Robot& robot, const IdentificationData& log, IdentificationOptions options) {
  options.loss = state.range(0) == 1 ? IdentificationOptions::Loss::kHuber : IdentificationOptions::Loss::kNone;
  options.physically_consistent = state.range(0) == 2;
  for (auto _ : state) {
    const IdentificationResult r = identify(robot, log, options);
    if (r.summary.termination != Termination::kSuccess) state.SkipWithError(r.summary.message.c_str());
    benchmark::DoNotOptimize(r.beta.data());
  }
}

void BM_Identify_Puma560_10k(benchmark::State& state) {
  const Robot robot = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/puma560.yaml");
  run(state, robot, multisine_log(robot, 10000), {});
}
BENCHMARK(BM_Identify_Puma560_10k)->Arg(0)->Arg(1)->Arg(2)->ArgName("mode")->Unit(benchmark::kMillisecond);

// The Panda URDF with the real log's shape: 14,000 samples, 7 joints, torque offsets, link-side torques.
void BM_Identify_Panda_14k(benchmark::State& state) {
  const Robot robot = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/panda.urdf");
  IdentificationOptions options;
  options.torque_offset = true;
  options.estimate_armature = false;
  run(state, robot, multisine_log(robot, 14000), options);
}
BENCHMARK(BM_Identify_Panda_14k)->Arg(0)->Arg(2)->ArgName("mode")->Unit(benchmark::kMillisecond);

}  // namespace
