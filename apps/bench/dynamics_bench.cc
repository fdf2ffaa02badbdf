// Dynamics speed. Targets (issue 4): PUMA 560 inverse dynamics <= 0.5 us per call, mass matrix <= 1 us (orocos KDL
// takes about 1.4 us and 1.8 us on this machine); a 10 s computed-torque simulation >= 100 times faster than real
// time. Issue 20: forward dynamics by the articulated-body algorithm <= 0.8 us (PUMA); the analytic derivatives of
// inverse dynamics in q and qd <= 5 us (6 joints), beside central differences (2 n calls of inverse dynamics each
// way). Issue 19: force control
// against an environment, measured as the real-time factor of the shipped table example.

#include <benchmark/benchmark.h>

#include <random>

#include "trajan/dynamics/forward_dynamics.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/inverse_dynamics_derivatives.h"
#include "trajan/dynamics/coriolis_matrix.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/simulation_setup.h"
#include "trajan/robot/inverse_kinematics.h"
#include "trajan/robot/kinematics.h"
#include "trajan/profiles/quintic.h"
#include "trajan/simulate/simulator.h"

namespace {

using namespace trajan;

const Robot& puma() {
  static const Robot robot = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/puma560.yaml");
  return robot;
}

const Robot& panda() {
  static const Robot robot = io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/panda.urdf");
  return robot;
}

// The precomputed chains repeated calls use (a simulation, a path grid, a controller).
const RigidBodyModel& puma_model() {
  static const RigidBodyModel model(puma());
  return model;
}

const RigidBodyModel& panda_model() {
  static const RigidBodyModel model(panda());
  return model;
}

struct States {
  std::vector<Eigen::VectorXd> q, qd, qdd;
};

States random_states(int joints = 6) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  States s;
  for (int k = 0; k < 256; ++k) {
    Eigen::VectorXd a(joints), b(joints), c(joints);
    for (int i = 0; i < joints; ++i) a[i] = u(rng), b[i] = u(rng), c[i] = u(rng);
    s.q.push_back(a);
    s.qd.push_back(b);
    s.qdd.push_back(c);
  }
  return s;
}

void BM_Puma560_InverseDynamics(benchmark::State& state) {
  const States s = random_states();
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(inverse_dynamics(puma_model(), s.q[i], s.qd[i], s.qdd[i]));
  }
}
BENCHMARK(BM_Puma560_InverseDynamics);

void BM_Panda_InverseDynamics(benchmark::State& state) {
  const States s = random_states(7);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(inverse_dynamics(panda_model(), s.q[i], s.qd[i], s.qdd[i]));
  }
}
BENCHMARK(BM_Panda_InverseDynamics);

void BM_Puma560_MassMatrix(benchmark::State& state) {
  const States s = random_states();
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mass_matrix(puma_model(), s.q[k++ & 255]));
}
BENCHMARK(BM_Puma560_MassMatrix);

void BM_Puma560_CoriolisMatrix(benchmark::State& state) {
  const States s = random_states();
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(coriolis_matrix(puma_model(), s.q[i], s.qd[i]));
  }
}
BENCHMARK(BM_Puma560_CoriolisMatrix);

void BM_Puma560_ForwardDynamics(benchmark::State& state) {
  const States s = random_states();
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(forward_dynamics(puma_model(), s.q[i], s.qd[i], s.qdd[i]));
  }
}
BENCHMARK(BM_Puma560_ForwardDynamics);

void BM_Panda_ForwardDynamics(benchmark::State& state) {
  const States s = random_states(7);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(forward_dynamics(panda_model(), s.q[i], s.qd[i], s.qdd[i]));
  }
}
BENCHMARK(BM_Panda_ForwardDynamics);

// Arg 0: the PUMA 560 (6 joints); 1: the Panda (7).
void BM_InverseDynamicsDerivatives(benchmark::State& state) {
  const RigidBodyModel& model = state.range(0) == 0 ? puma_model() : panda_model();
  const States s = random_states(model.num_joints());
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(inverse_dynamics_derivatives(model, s.q[i], s.qd[i], s.qdd[i]));
  }
}
BENCHMARK(BM_InverseDynamicsDerivatives)->Arg(0)->Arg(1)->ArgName("panda");

// The same by central differences, for comparison: 4 n calls of inverse dynamics.
void BM_InverseDynamicsDerivatives_CentralDifferences(benchmark::State& state) {
  const RigidBodyModel& model = state.range(0) == 0 ? puma_model() : panda_model();
  const int n = model.num_joints();
  const States s = random_states(n);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    Eigen::MatrixXd d(n, 2 * n);
    for (int j = 0; j < 2 * n; ++j) {
      Eigen::VectorXd up_q = s.q[i], down_q = s.q[i], up_qd = s.qd[i], down_qd = s.qd[i];
      (j < n ? up_q[j] : up_qd[j - n]) += 1e-6;
      (j < n ? down_q[j] : down_qd[j - n]) -= 1e-6;
      d.col(j) = (inverse_dynamics(model, up_q, up_qd, s.qdd[i]) - inverse_dynamics(model, down_q, down_qd, s.qdd[i])) /
                 2e-6;
    }
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_InverseDynamicsDerivatives_CentralDifferences)->Arg(0)->Arg(1)->ArgName("panda");

// 10 s of computed-torque tracking (kp 400, kv 40) of a quintic from `from` to `to`, logged at 100 Hz.
void computed_torque_10s(benchmark::State& state, const Robot& robot, const Eigen::VectorXd& from,
                         const Eigen::VectorXd& to, const SimulationOptions& options) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(from.size());
  const PiecewisePolynomial desired = quintic(from, to, zero, zero, zero, zero, 10.0);
  ControllerSettings settings;
  settings.kp = Eigen::VectorXd::Constant(from.size(), 400.0);
  settings.kv = Eigen::VectorXd::Constant(from.size(), 40.0);
  const auto controller = make_controller(settings, robot);
  std::vector<double> t;
  for (int k = 0; k <= 1000; ++k) t.push_back(0.01 * k);
  for (auto _ : state) {
    const SimulationResult r = simulate(robot, *controller, desired, t, options);
    if (r.summary.termination != Termination::kSuccess) state.SkipWithError(r.summary.message.c_str());
    state.counters["real_time_factor"] = 10.0 / r.summary.wall_time;
    state.counters["steps"] = static_cast<double>(r.summary.steps);
    state.counters["rejected"] = static_cast<double>(r.summary.error_test_failures);
    state.counters["split"] = static_cast<double>(r.summary.split_periods);
  }
}

// The PUMA 560: continuous control, or a 1 kHz zero-order hold integrated by CVODES's BDF or by the Runge-Kutta
// periods (split at the friction's stiff part near rest).
void BM_Puma560_ComputedTorque_10s(benchmark::State& state) {
  Eigen::VectorXd from(6), to(6);
  from << 0, 0.8, -3.1, 0, 0.8, 0;
  to << 1.5, 0.5, -2.5, 0.5, -0.5, 3.0;
  SimulationOptions options;
  options.control_rate = static_cast<double>(state.range(0));
  options.method = state.range(1) == 1 ? SimulationOptions::Method::kRungeKutta4 : SimulationOptions::Method::kBdf;
  computed_torque_10s(state, puma(), from, to, options);
}
BENCHMARK(BM_Puma560_ComputedTorque_10s)
    ->Args({0, 0})
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->Unit(benchmark::kMillisecond)
    ->ArgNames({"control_hz", "rk4"});

// The Panda URDF (viscous friction only: not stiff at rest), 1 kHz hold, RK4 per period.
void BM_Panda_ComputedTorque_10s(benchmark::State& state) {
  Eigen::VectorXd from(7), to(7);
  from << 0, -0.5, 0, -2.0, 0, 1.5, 0.8;
  to << 1.0, 0.3, 0.5, -1.2, 0.5, 2.2, -0.4;
  SimulationOptions options;
  options.control_rate = 1000.0;
  options.method = SimulationOptions::Method::kRungeKutta4;
  computed_torque_10s(state, panda(), from, to, options);
}
BENCHMARK(BM_Panda_ComputedTorque_10s)->Unit(benchmark::kMillisecond);

// problems/puma560_table.yaml's settings (hybrid-selection at a 1 kHz hold on a compliant table, 5 % model error),
// or the same line on a rigid table under hybrid-constrained: 3 s drawing 10 cm in joint space, logged at 100 Hz.
void BM_Puma560_ForceControl_Table(benchmark::State& state) {
  io::SimulationSetup setup =
      io::load_simulation_setup(std::string(TRAJAN_SOURCE_DIR) + "/problems/puma560_table.yaml");
  const double deg = M_PI / 180.0;
  Eigen::VectorXd seed(6);
  seed << 0, 45 * deg, -180 * deg, 0, 45 * deg, 0;
  Eigen::Isometry3d pose = forward_kinematics(setup.plant, seed);
  pose.translation() = setup.options.environment.point;
  const Eigen::VectorXd from = inverse_kinematics(setup.plant, pose, seed).q;
  pose.translation().x() += 0.1;
  const Eigen::VectorXd to = inverse_kinematics(setup.plant, pose, from).q;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  const PiecewisePolynomial desired = quintic(from, to, zero, zero, zero, zero, 3.0);
  if (state.range(0) == 1) {
    setup.options.environment.type = Environment::Type::kRigidPlane;
    setup.controller.type = "hybrid-constrained";
    setup.controller.kp = Eigen::VectorXd::Constant(6, 400.0);
    setup.controller.kv = Eigen::VectorXd::Constant(6, 40.0);
  }
  const auto controller = make_controller(setup.controller, setup.model);
  std::vector<double> t;
  for (int k = 0; k <= 300; ++k) t.push_back(0.01 * k);
  for (auto _ : state) {
    const SimulationResult r = simulate(setup.plant, *controller, desired, t, setup.options);
    if (r.summary.termination != Termination::kSuccess) state.SkipWithError(r.summary.message.c_str());
    state.counters["real_time_factor"] = 3.0 / r.summary.wall_time;
    state.counters["force_max_error"] = r.summary.force_max_error;
  }
}
BENCHMARK(BM_Puma560_ForceControl_Table)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->ArgName("rigid");

}  // namespace
