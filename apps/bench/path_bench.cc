// Time-optimal path parameterisation (issue 21). Target: 6 joints, 1,000 grid points, velocity + acceleration +
// torque limits < 20 ms (TOPP-RA's Python implementation takes about 0.4 s at 1,001 points).

#include <benchmark/benchmark.h>

#include "trajan/io/robot_file.h"
#include "trajan/path/joint_path.h"
#include "trajan/path/time_optimal_parameterisation.h"

namespace {

using namespace trajan;

// The UR5 (its URDF's velocity limits) through five postures; arg 1: with torque limits at 40 % of its efforts
// (its full efforts never bind on this path).
void BM_Topp_Ur5_1000Points(benchmark::State& state) {
  Robot ur5 = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/ur5.urdf");
  for (Link& l : ur5.links) l.torque_limit *= 0.4;
  std::vector<Eigen::VectorXd> waypoints(5, Eigen::VectorXd(6));
  waypoints[0] << 0.0, -1.2, 1.0, -1.0, -1.5, 0.0;
  waypoints[1] << 0.6, -1.6, 1.4, -0.6, -1.2, 0.8;
  waypoints[2] << 1.2, -1.0, 0.8, -1.4, -1.6, 1.6;
  waypoints[3] << 0.8, -0.6, 0.4, -1.0, -1.0, 0.6;
  waypoints[4] << 0.2, -1.4, 1.2, -0.8, -1.4, -0.4;
  const PiecewisePolynomial path = joint_path(waypoints);
  JointLimits limits = JointLimits::unlimited(6);
  for (int i = 0; i < 6; ++i) {
    limits.velocity[i] = ur5.links[i].velocity_limit;
    limits.acceleration[i] = 40.0;  // high enough that the torque limits bind
  }
  ParameterisationOptions options;
  options.grid_intervals = 1000;
  if (state.range(0) == 1) options.robot = &ur5;
  for (auto _ : state) {
    const TimeOptimalPath t = time_optimal_parameterisation(path, limits, options);
    benchmark::DoNotOptimize(t.trajectory);
    state.counters["duration_s"] = t.duration();
    state.counters["friction_passes"] = t.friction_passes;
  }
}
BENCHMARK(BM_Topp_Ur5_1000Points)->Arg(0)->Arg(1)->ArgName("torque")->Unit(benchmark::kMillisecond);

}  // namespace
