// Time-optimal path parameterisation (issue 21). Target: 6 joints, 1,000 grid points, velocity + acceleration +
// torque limits < 20 ms (TOPP-RA's Python implementation takes about 0.4 s at 1,001 points); and the jerk-limited
// stage (no target: none of the anchors has one).

#include <benchmark/benchmark.h>

#include <cmath>

#include "trajan/io/robot_file.h"
#include "trajan/path/jerk_limited_parameterisation.h"
#include "trajan/path/joint_path.h"
#include "trajan/path/linear_circular_path.h"
#include "trajan/path/time_optimal_parameterisation.h"

namespace {

using namespace trajan;

// The UR5 (its URDF's velocity limits) through five postures.
PiecewisePolynomial ur5_path() {
  std::vector<Eigen::VectorXd> waypoints(5, Eigen::VectorXd(6));
  waypoints[0] << 0.0, -1.2, 1.0, -1.0, -1.5, 0.0;
  waypoints[1] << 0.6, -1.6, 1.4, -0.6, -1.2, 0.8;
  waypoints[2] << 1.2, -1.0, 0.8, -1.4, -1.6, 1.6;
  waypoints[3] << 0.8, -0.6, 0.4, -1.0, -1.0, 0.6;
  waypoints[4] << 0.2, -1.4, 1.2, -0.8, -1.4, -0.4;
  return joint_path(waypoints);
}

// The UR5 with torque limits at 40 % of its efforts (its full efforts never bind on this path).
Robot ur5_at_40_percent() {
  Robot ur5 = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/ur5.urdf");
  for (Link& l : ur5.links) l.torque_limit *= 0.4;
  return ur5;
}

// Its URDF's velocity limits, accelerations of 40 rad/s^2 (high enough that the torque limits bind), the given jerk.
JointLimits ur5_limits(const Robot& ur5, double jerk) {
  JointLimits limits = JointLimits::unlimited(6);
  for (int i = 0; i < 6; ++i) {
    limits.velocity[i] = ur5.links[i].velocity_limit;
    limits.acceleration[i] = 40.0;
    limits.jerk[i] = jerk;
  }
  return limits;
}

// Arg 1: with the torque limits.
void BM_Topp_Ur5_1000Points(benchmark::State& state) {
  const Robot ur5 = ur5_at_40_percent();
  const PiecewisePolynomial path = ur5_path();
  const JointLimits limits = ur5_limits(ur5, INFINITY);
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

// path-min-time as it runs, torque limits at 40 %. Arg 0: no jerk limits, TOPP-RA then the uniform slow-down that
// makes the limits hold between the grid points (torque checked at 5 points per interval). Arg 500: jerk limits of
// 500 rad/s^3, the jerk-limited stage (issue 21, item 3) after TOPP-RA, its NLP on its default 100 intervals.
void BM_PathMinTime_Ur5(benchmark::State& state) {
  const Robot ur5 = ur5_at_40_percent();
  const PiecewisePolynomial path = ur5_path();
  const JointLimits limits = ur5_limits(ur5, state.range(0) == 0 ? INFINITY : static_cast<double>(state.range(0)));
  ParameterisationOptions options;
  options.robot = &ur5;
  for (auto _ : state) {
    const TimeOptimalPath t = parameterise_path(path, limits, options);
    benchmark::DoNotOptimize(t.trajectory);
    state.counters["duration_s"] = t.duration();
    state.counters["time_scale"] = t.time_scale;
    if (t.jerk_stage.ran) {
      state.counters["topp_ra_s"] = t.jerk_stage.seed_duration;
      state.counters["iterations"] = t.jerk_stage.solver.iterations;
    }
  }
}
BENCHMARK(BM_PathMinTime_Ur5)->Arg(0)->Arg(500)->ArgName("jerk")->Unit(benchmark::kMillisecond);

// path-min-time along the shipped linear-circular square (R^3: lines and arcs of radius 0.05, 0.25 m/s, 1 m/s^2),
// 1,000 intervals: the path built from the lines and arcs, TOPP-RA and the slow-down.
void BM_PathMinTime_LinearCircularSquare(benchmark::State& state) {
  Eigen::MatrixXd points(5, 3);
  points << 0.4, -0.2, 0.3, 0.6, -0.2, 0.3, 0.6, 0.2, 0.3, 0.4, 0.2, 0.4, 0.4, -0.2, 0.3;
  JointLimits limits = JointLimits::unlimited(3);
  limits.velocity.setConstant(0.25);
  limits.acceleration.setConstant(1.0);
  for (auto _ : state) {
    const PiecewisePolynomial path = polynomial_path(LinearCircularPath(points, {.radius = 0.05, .deviation = {}}));
    const TimeOptimalPath t = parameterise_path(path, limits, {});
    benchmark::DoNotOptimize(t.trajectory);
    state.counters["duration_s"] = t.duration();
  }
}
BENCHMARK(BM_PathMinTime_LinearCircularSquare)->Unit(benchmark::kMillisecond);

}  // namespace
