#include "trajan/simulate/simulator.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/robots.h"
#include "support/time_grid.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/profiles/quintic.h"
#include "trajan/robot/kinematics.h"

using Catch::Matchers::Contains;
using namespace trajan;
using namespace trajan::test;

namespace {

double energy(const Robot& r, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  double potential = 0.0;
  const std::vector<Frame<double>> frames = link_frames<double>(r, q);
  for (int i = 0; i < r.num_joints(); ++i) {
    potential -= r.links[i].mass * r.gravity.dot(frames[i].R * r.links[i].com + frames[i].p);
  }
  return 0.5 * qd.dot(mass_matrix(r, q) * qd) + potential;
}

PiecewisePolynomial quintic_move(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double T) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(from.size());
  return quintic(from, to, zero, zero, zero, zero, T);
}

ControllerSettings gains(const std::string& type, int n, double kp, double kv) {
  ControllerSettings s;
  s.type = type;
  s.kp = Eigen::VectorXd::Constant(n, kp);
  s.kv = Eigen::VectorXd::Constant(n, kv);
  return s;
}

}  // namespace

TEST_CASE("free motion without friction conserves energy over 5 s", "[simulate]") {
  const Robot r = rigid(load_shipped_robot("puma560.yaml"));
  SimulationOptions o;
  o.relative_tolerance = 1e-11;
  o.absolute_tolerance = 1e-12;
  o.initial_qd = Eigen::VectorXd::Constant(6, 0.5);
  const PiecewisePolynomial hold = PiecewisePolynomial::constant(Eigen::VectorXd::Constant(6, 0.2), 0.0, 5.0);
  const auto none = make_controller(gains("none", 6, 1, 1), r);
  const SimulationResult s = simulate(r, *none, hold, time_grid(0.0, 5.0, 0.01), o);
  REQUIRE(s.summary.termination == Termination::kSuccess);
  const double e0 = energy(r, s.log.q.front(), s.log.qd.front());
  double drift = 0.0;
  for (std::size_t k = 0; k < s.log.t.size(); ++k) drift = std::max(drift, std::abs(energy(r, s.log.q[k], s.log.qd[k]) - e0));
  INFO("energy " << e0 << " J, drift " << drift << " J; " << s.summary.brief_report());
  CHECK(drift < 1e-6 * std::abs(e0));
}

TEST_CASE("PD regulation converges (Proposition 3), its Lyapunov function never increasing", "[simulate]") {
  Robot r = load_shipped_robot("twolink.yaml");
  r.gravity = Eigen::Vector3d(0, 0, -9.81);  // perpendicular to the plane of motion: N = 0, as Proposition 3 needs
  const Eigen::Vector2d goal(1.0, -0.5);
  const PiecewisePolynomial target = PiecewisePolynomial::constant(goal, 0.0, 20.0);
  SimulationOptions o;
  o.initial_q = Eigen::Vector2d(-0.5, 1.0);
  o.initial_qd = Eigen::Vector2d::Zero();
  const auto pd = make_controller(gains("pd", 2, 20.0, 8.0), r);
  const SimulationResult s = simulate(r, *pd, target, time_grid(0.0, 20.0, 0.01), o);
  REQUIRE(s.summary.termination == Termination::kSuccess);
  double previous = INFINITY;
  for (std::size_t k = 0; k < s.log.t.size(); ++k) {
    const Eigen::VectorXd e = s.log.q[k] - goal, qd = s.log.qd[k];
    const double V = 0.5 * qd.dot(mass_matrix(r, s.log.q[k]) * qd) + 0.5 * 20.0 * e.squaredNorm();
    CHECK(V <= previous + 1e-9);
    previous = V;
  }
  CHECK((s.log.q.back() - goal).norm() < 1e-6);
}

TEST_CASE("computed torque with the exact model tracks a quintic to 1e-6 rad", "[simulate]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  Eigen::VectorXd from(6), to(6);
  from << 0, 0.5, -1.0, 0, 0.3, 0;
  to << 1.0, 1.2, -2.0, 0.5, -0.5, 2.0;
  const PiecewisePolynomial desired = quintic_move(from, to, 2.0);
  const auto ct = make_controller(gains("computed-torque", 6, 100.0, 20.0), r);
  const SimulationResult s = simulate(r, *ct, desired, time_grid(0.0, 2.0, 0.001), SimulationOptions{});
  REQUIRE(s.summary.termination == Termination::kSuccess);
  INFO(s.summary.brief_report());
  CHECK(s.summary.max_error.maxCoeff() < 1e-6);
}

TEST_CASE("augmented PD tracks from an initial offset (Proposition 4)", "[simulate]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  const PiecewisePolynomial desired = quintic_move(Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 1.5), 3.0);
  SimulationOptions o;
  o.initial_q = Eigen::Vector2d(0.1, -0.1);
  const auto apd = make_controller(gains("augmented-pd", 2, 100.0, 20.0), r);
  const SimulationResult s = simulate(r, *apd, desired, time_grid(0.0, 5.0, 0.01), o);
  REQUIRE(s.summary.termination == Termination::kSuccess);
  CHECK((s.log.q_desired.front() - s.log.q.front()).norm() > 0.1);
  CHECK((s.log.q_desired.back() - s.log.q.back()).norm() < 1e-4);
}

TEST_CASE("workspace PD controllers bring the tool to the target", "[simulate]") {
  Robot r = load_shipped_robot("twolink.yaml");
  const PiecewisePolynomial desired = quintic_move(Eigen::Vector2d(0.3, 0.8), Eigen::Vector2d(0.9, 1.2), 2.0);
  for (const char* type : {"workspace-pd", "augmented-workspace-pd"}) {
    ControllerSettings settings = gains(type, 2, 200.0, 30.0);
    settings.task_axes = {0, 1};
    if (std::string(type) == "workspace-pd") r.gravity.setZero();  // plain PD has no gravity term
    const auto c = make_controller(settings, r);
    const SimulationResult s = simulate(r, *c, desired, time_grid(0.0, 6.0, 0.01), SimulationOptions{});
    INFO(type << ": " << s.summary.brief_report());
    REQUIRE(s.summary.termination == Termination::kSuccess);
    const Eigen::Vector3d tool = forward_kinematics(r, s.log.q.back()).translation();
    const Eigen::Vector3d goal = forward_kinematics(r, Eigen::Vector2d(0.9, 1.2)).translation();
    CHECK((tool - goal).norm() < 1e-4);
  }
}

TEST_CASE("adaptive computed torque: Lyapunov function non-increasing, error decaying (Proposition 5)",
          "[simulate]") {
  const Robot plant = load_shipped_robot("twolink.yaml");
  Robot model = plant;  // the controller starts from masses 30 % off
  for (Link& l : model.links) l.mass *= 1.3;
  const double gain = 20.0, kp = 25.0, kv = 10.0;
  const PiecewisePolynomial desired = quintic_move(Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, -1.0), 4.0);
  SimulationOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-11;
  o.initial_q = Eigen::Vector2d(0.05, 0.02);
  ControllerSettings settings = gains("adaptive-computed-torque", 2, kp, kv);
  settings.adaptation_gain = gain;
  const auto c = make_controller(settings, model);
  const SimulationResult s = simulate(plant, *c, desired, time_grid(0.0, 20.0, 0.01), o);
  REQUIRE(s.summary.termination == Termination::kSuccess);
  const Eigen::VectorXd all = parameter_vector(plant);
  Eigen::VectorXd pi(20);  // the adapted part: the 10 inertial parameters of each link
  for (int i = 0; i < 2; ++i) pi.segment<10>(10 * i) = all.segment<10>(kParametersPerLink * i);
  const double p12 = 1.0 / (2.0 * kp), p22 = (2.0 * p12 + 1.0) / (2.0 * kv), p11 = kv * p12 + kp * p22;
  double previous = INFINITY;
  for (std::size_t k = 0; k < s.log.t.size(); ++k) {
    const DesiredState d = desired_state(desired, s.log.t[k]);
    const Eigen::VectorXd e = d.q - s.log.q[k], edot = d.qd - s.log.qd[k];
    const double V = 0.5 * (p11 * e.squaredNorm() + 2 * p12 * e.dot(edot) + p22 * edot.squaredNorm()) +
                     0.5 / gain * (pi - s.log.controller_states[k]).squaredNorm();
    CHECK(V <= previous + 1e-8);
    previous = V;
  }
  const double initial = (s.log.q_desired.front() - s.log.q.front()).norm();
  CHECK((s.log.q_desired.back() - s.log.q.back()).norm() < 0.01 * initial);
}

TEST_CASE("sampled-data control at 1 kHz stays close to continuous control", "[simulate]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  const PiecewisePolynomial desired = quintic_move(Eigen::VectorXd::Zero(6), Eigen::VectorXd::Constant(6, 1.0), 2.0);
  const auto ct = make_controller(gains("computed-torque", 6, 100.0, 20.0), r);
  SimulationOptions sampled;
  sampled.control_rate = 1000.0;
  const std::vector<double> t = time_grid(0.0, 2.0, 0.01);
  const SimulationResult a = simulate(r, *ct, desired, t, SimulationOptions{});
  const SimulationResult b = simulate(r, *ct, desired, t, sampled);
  INFO(a.summary.brief_report());
  INFO(b.summary.brief_report());
  REQUIRE(a.summary.termination == Termination::kSuccess);
  REQUIRE(b.summary.termination == Termination::kSuccess);
  double gap = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) gap = std::max(gap, (a.log.q[k] - b.log.q[k]).cwiseAbs().maxCoeff());
  INFO("largest gap " << gap << " rad; " << b.summary.brief_report());
  CHECK(gap < 1e-3);
  CHECK(gap > 0.0);  // the hold is really applied
}

TEST_CASE("a CVODES failure keeps the log up to the failure and names CVODES's flag", "[simulate]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  const PiecewisePolynomial desired = quintic_move(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), 2.0);
  SimulationOptions o;
  o.max_steps = 20;
  const auto ct = make_controller(gains("computed-torque", 2, 100.0, 20.0), r);
  const SimulationResult s = simulate(r, *ct, desired, time_grid(0.0, 2.0, 0.01), o);
  CHECK(s.summary.termination == Termination::kFailure);
  CHECK_THAT(s.summary.message, Contains("CV_TOO_MUCH_WORK"));
  CHECK(!s.log.t.empty());
  CHECK(s.summary.final_time < 2.0);
}

TEST_CASE("torques saturate at the plant's limits", "[simulate]") {
  Robot r = load_shipped_robot("twolink.yaml");
  for (Link& l : r.links) l.torque_limit = 5.0;
  const PiecewisePolynomial desired = quintic_move(Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 2), 0.5);
  const auto ct = make_controller(gains("computed-torque", 2, 100.0, 20.0), r);
  const SimulationResult s = simulate(r, *ct, desired, time_grid(0.0, 1.0, 0.01), SimulationOptions{});
  CHECK(s.summary.max_torque.maxCoeff() <= 5.0);
  CHECK(s.summary.max_torque_ratio.maxCoeff() == 1.0);
}

TEST_CASE("Adams (non-stiff) integration agrees with BDF", "[simulate]") {
  const Robot r = rigid(load_shipped_robot("twolink.yaml"));
  const PiecewisePolynomial desired = quintic_move(Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, -0.5), 2.0);
  const auto ct = make_controller(gains("computed-torque", 2, 100.0, 20.0), r);
  SimulationOptions adams;
  adams.method = SimulationOptions::Method::kAdams;
  adams.initial_q = Eigen::Vector2d(0.05, 0.0);
  SimulationOptions bdf = adams;
  bdf.method = SimulationOptions::Method::kBdf;
  const std::vector<double> t = time_grid(0.0, 2.0, 0.05);
  const SimulationResult a = simulate(r, *ct, desired, t, adams), b = simulate(r, *ct, desired, t, bdf);
  REQUIRE(a.summary.termination == Termination::kSuccess);
  for (std::size_t k = 0; k < t.size(); ++k) CHECK((a.log.q[k] - b.log.q[k]).norm() < 1e-6);
}
