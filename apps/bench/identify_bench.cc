// Identification speed. Target (issue 5): a 6-joint robot, 10,000 samples, identified in under 1 s for each mode.

#include <benchmark/benchmark.h>

#include <cmath>

#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/identify/identifier.h"
#include "trajan/io/robot_file.h"

namespace {

using namespace trajan;

// 10,000 samples of a multi-sine motion of the PUMA 560 with its exact torques.
IdentificationData puma_log(const Robot& r) {
  const int samples = 10000, n = 6;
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
  }
  return d;
}

void BM_Identify_Puma560_10k(benchmark::State& state) {
  const Robot robot = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/puma560.yaml");
  const IdentificationData log = puma_log(robot);
  IdentificationOptions options;
  options.loss = state.range(0) == 1 ? IdentificationOptions::Loss::kHuber : IdentificationOptions::Loss::kNone;
  options.physically_consistent = state.range(0) == 2;
  for (auto _ : state) {
    const IdentificationResult r = identify(robot, log, options);
    if (r.summary.termination != Termination::kSuccess) state.SkipWithError(r.summary.message.c_str());
    benchmark::DoNotOptimize(r.beta.data());
  }
}
BENCHMARK(BM_Identify_Puma560_10k)->Arg(0)->Arg(1)->Arg(2)->ArgName("mode")->Unit(benchmark::kMillisecond);

}  // namespace
