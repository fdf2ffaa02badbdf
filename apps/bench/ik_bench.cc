// Inverse kinematics speed. Target (issue 7): the PUMA 560, warm-started along a path (each pose seeded by the
// previous solution), under 10 us per pose.

#include <benchmark/benchmark.h>

#include "trajan/io/robot_file.h"
#include "trajan/robot/inverse_kinematics.h"
#include "trajan/robot/kinematics.h"

namespace {

using namespace trajan;

void BM_Ik_Puma560_AlongPath(benchmark::State& state) {
  const Robot puma = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/puma560.yaml");
  // 1,000 poses of a joint-space line, 1 ms apart at about 1 rad/s per joint.
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 0.3, -0.6, 0.4, 0.5, 0.9, -0.4).finished();
  const Eigen::VectorXd q1 = (Eigen::VectorXd(6) << 1.2, 0.2, -0.3, -0.6, 1.4, 0.8).finished();
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 1000; ++k) poses.push_back(forward_kinematics(puma, q0 + (q1 - q0) * (k / 999.0)));
  int iterations = 0;
  for (auto _ : state) {
    Eigen::VectorXd q = q0;
    iterations = 0;
    for (const Eigen::Isometry3d& pose : poses) {
      const IkResult r = inverse_kinematics(puma, pose, q);
      q = r.q;
      iterations += r.summary.iterations;
    }
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(poses.size()));  // poses per second
  state.counters["iterations_per_pose"] = iterations / 1000.0;
}
BENCHMARK(BM_Ik_Puma560_AlongPath)->Unit(benchmark::kMillisecond);

}  // namespace
