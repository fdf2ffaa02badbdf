// Force control and hybrid position/force control against an environment (issue 19): the notes' Problems 2 and 3.

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "support/robots.h"
#include "support/time_grid.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/workspace.h"
#include "trajan/io/log_csv.h"
#include "trajan/profiles/quintic.h"
#include "trajan/robot/inverse_kinematics.h"
#include "trajan/robot/kinematics.h"
#include "trajan/simulate/plane_constraint.h"
#include "trajan/simulate/simulator.h"

using Catch::Matchers::Contains;
using namespace trajan;
using namespace trajan::test;

namespace {

// One prismatic joint along base z carrying `mass` (the tool at the joint: x = (0, 0, q)).
Robot slider(double mass, const Eigen::Vector3d& gravity) {
  Robot r;
  r.name = "slider";
  r.gravity = gravity;
  Link l;
  l.name = "z";
  l.type = JointType::kPrismatic;
  l.mass = mass;
  l.inertia = Eigen::Matrix3d::Identity() * 0.01;
  r.links.push_back(l);
  return r;
}

Environment floor_at_zero(double stiffness, double damping) {
  Environment e;
  e.type = Environment::Type::kCompliantPlane;
  e.normal = Eigen::Vector3d::UnitZ();
  e.stiffness = stiffness;
  e.damping = damping;
  return e;
}

SimulationOptions accurate(const Environment& e) {
  SimulationOptions o;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-12;
  o.environment = e;
  return o;
}

// The joint trajectory whose tool follows path(t) = (x, xd, xdd) with a fixed orientation R (rows 0-5 of the
// geometric Jacobian), or with the position only along the base axes `rows`: inverse kinematics at every sample,
// velocities and accelerations from J qd = xd and J qdd = xdd - Jdot qd, joined by quintic Hermite segments.
using ToolPath = std::function<void(double, Eigen::Vector3d&, Eigen::Vector3d&, Eigen::Vector3d&)>;
PiecewisePolynomial along_tool_path(const Robot& r, const ToolPath& path, Eigen::VectorXd q, const Eigen::Matrix3d& R,
                                    const std::vector<int>& rows, double duration, double step) {
  io::JointSamples s;
  const std::vector<double> times = time_grid(0.0, duration, step);
  const int n = r.num_joints();
  s.q.resize(times.size(), n);
  s.qd.resize(times.size(), n);
  s.qdd.resize(times.size(), n);
  IkOptions ik;
  ik.position_only = rows.size() < 6;
  for (std::size_t k = 0; k < times.size(); ++k) {
    Eigen::Vector3d x, xd, xdd;
    path(times[k], x, xd, xdd);
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = R;
    target.translation() = x;
    const IkResult solved = inverse_kinematics(r, target, q, ik);
    REQUIRE(solved.summary.position_error < 1e-12);
    q = solved.q;
    Eigen::VectorXd twist = Eigen::VectorXd::Zero(6), twist_rate = Eigen::VectorXd::Zero(6);
    twist.head<3>() = xd;
    twist_rate.head<3>() = xdd;
    const Eigen::MatrixXd J6 = geometric_jacobian(r, q);
    Eigen::MatrixXd J(rows.size(), n);
    Eigen::VectorXd v(rows.size()), a(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) J.row(i) = J6.row(rows[i]), v[i] = twist[rows[i]];
    const Eigen::VectorXd qd = J.partialPivLu().solve(v);
    const Eigen::MatrixXd Jdot6 = geometric_jacobian_derivative(r, q, qd);
    for (std::size_t i = 0; i < rows.size(); ++i) a[i] = twist_rate[rows[i]] - Jdot6.row(rows[i]).dot(qd);
    s.t.push_back(times[k]);
    s.q.row(k) = q.transpose();
    s.qd.row(k) = qd.transpose();
    s.qdd.row(k) = J.partialPivLu().solve(a).transpose();
  }
  return io::interpolate_samples(s);
}

// The two-link arm's joints with the tool at (x, y).
Eigen::VectorXd two_link_posture(const Robot& r, double x, double y) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(x, y, 0.0);
  IkOptions ik;
  ik.position_only = true;
  const IkResult solved = inverse_kinematics(r, target, Eigen::Vector2d(-0.5, 1.5), ik);
  REQUIRE(solved.summary.position_error < 1e-12);
  return solved.q;
}

// A rest-to-rest quintic from `from` to `to` over [0, T], then at rest: (x, xd, xdd) at t.
ToolPath quintic_line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double T) {
  return [=](double t, Eigen::Vector3d& x, Eigen::Vector3d& xd, Eigen::Vector3d& xdd) {
    const double u = std::clamp(t / T, 0.0, 1.0);
    const double s = u * u * u * (10 - 15 * u + 6 * u * u), ds = 30 * u * u * (1 - u) * (1 - u) / T;
    const double dds = 60 * u * (1 - u) * (1 - 2 * u) / (T * T);
    x = from + s * (to - from);
    xd = ds * (to - from);
    xdd = dds * (to - from);
  };
}

// At every log row, the force recovered from the torques, J^T F = M qdd + h - tau, along the plane's normal (by
// least squares) equals the logged multiplier, and nothing of J^T F is left off the normal.
void check_multiplier_is_the_recovered_force(const Robot& r, const Eigen::Vector3d& normal, const SimulationLog& log,
                                             double tolerance) {
  for (std::size_t k = 0; k < log.t.size(); ++k) {
    const Eigen::VectorXd At = geometric_jacobian(r, log.q[k]).topRows<3>().transpose() * normal;
    const Eigen::VectorXd JtF = inverse_dynamics(r, log.q[k], log.qd[k], log.qdd[k]) - log.tau[k];
    const double lambda = At.dot(JtF) / At.squaredNorm();
    INFO("t = " << log.t[k]);
    CHECK(lambda == Approx(log.multiplier[k]).margin(tolerance));
    CHECK((JtF - At * lambda).norm() < tolerance);
  }
}

ControllerSettings hybrid_constrained(int n, const Eigen::Vector3d& normal) {
  ControllerSettings s;
  s.type = "hybrid-constrained";
  s.kp = Eigen::VectorXd::Constant(n, 100.0);
  s.kv = Eigen::VectorXd::Constant(n, 20.0);
  s.force_gain = 0.5;
  s.surface_normal = normal;
  return s;
}

}  // namespace

TEST_CASE("explicit force control on a compliant floor: the second-order step response its gains predict",
          "[simulate][force]") {
  // m d'' + ((1 + Kf) D + Kv) d' + (1 + Kf) K d = (1 + Kf) f_d for the penetration d (gravity compensated).
  const double m = 2.0, K = 1e4, D = 20.0, kf = 1.0, f_d = 10.0;
  const double omega = std::sqrt((1 + kf) * K / m), zeta = 0.5;
  const double kv = 2 * zeta * omega * m - (1 + kf) * D;
  const Robot r = slider(m, Eigen::Vector3d(0, 0, -9.81));
  Environment floor = floor_at_zero(K, D);
  floor.desired_force = f_d;
  ControllerSettings s;
  s.type = "force";
  s.task_axes = {2};
  s.kp = s.kv = Eigen::VectorXd::Constant(1, kv);
  s.force_gain = kf;
  const auto controller = make_controller(s, r);
  const PiecewisePolynomial hold = PiecewisePolynomial::constant(Eigen::VectorXd::Zero(1), 0.0, 0.3);
  const SimulationResult sim = simulate(r, *controller, hold, time_grid(0.0, 0.3, 0.001), accurate(floor));
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  const double d_end = f_d / K, omega_d = omega * std::sqrt(1 - zeta * zeta);
  double worst = 0.0;
  for (std::size_t k = 0; k < sim.log.t.size(); ++k) {
    const double t = sim.log.t[k], decay = std::exp(-zeta * omega * t);
    const double d = d_end * (1 - decay * (std::cos(omega_d * t) + zeta * omega / omega_d * std::sin(omega_d * t)));
    const double d_rate = d_end * omega * omega / omega_d * decay * std::sin(omega_d * t);
    worst = std::max(worst, std::abs(sim.log.force[k].z() - (K * d + D * d_rate)));
    CHECK(sim.log.distance[k] <= 0.0);
  }
  INFO(sim.summary.brief_report());
  CHECK(worst < 1e-6 * f_d);
  CHECK(sim.summary.contact_losses == 0);
  CHECK(sim.summary.force_max_error == Approx(f_d).epsilon(1e-12));  // at t = 0, before the force rises
}

TEST_CASE("explicit force control: the integral removes a gravity model error", "[simulate][force]") {
  const Robot plant = slider(2.0, Eigen::Vector3d(0, 0, -9.81));
  const Robot model = slider(2.2, Eigen::Vector3d(0, 0, -9.81));  // 10 % heavier: gravity over-compensated
  Environment floor = floor_at_zero(1e4, 20.0);
  floor.desired_force = 10.0;
  floor.force_ramp = 0.1;
  ControllerSettings s;
  s.type = "force";
  s.task_axes = {2};
  s.kp = s.kv = Eigen::VectorXd::Constant(1, 140.0);
  s.force_gain = 1.0;
  const PiecewisePolynomial hold = PiecewisePolynomial::constant(Eigen::VectorXd::Zero(1), 0.0, 3.0);
  const double bias = 0.2 * 9.81 / (1 + s.force_gain);  // the proportional loop leaves m_error g / (1 + Kf)
  for (double ki : {0.0, 20.0}) {
    s.force_integral_gain = ki;
    const SimulationResult sim =
        simulate(plant, *make_controller(s, model), hold, time_grid(0.0, 3.0, 0.01), accurate(floor));
    REQUIRE(sim.summary.termination == Termination::kSuccess);
    const double error = sim.log.force_desired.back().z() - sim.log.force.back().z();
    INFO("ki " << ki << ": final force error " << error);
    if (ki == 0.0) CHECK(std::abs(error) == Approx(bias).epsilon(1e-6));
    if (ki > 0.0) CHECK(std::abs(error) < 1e-6);
  }
}

TEST_CASE("contact made and broken at roots: an elastic bounce ends where the closed form says", "[simulate][force]") {
  // No gravity, no control: the slider flies down at v0, a spring floor (no damping) returns it at -v0 after half a
  // period pi sqrt(m / K) in contact.
  const double m = 1.5, K = 2e4, v0 = 0.4, z0 = 0.02, T = 0.2;
  const Robot r = slider(m, Eigen::Vector3d::Zero());
  SimulationOptions o = accurate(floor_at_zero(K, 0.0));
  o.initial_q = Eigen::VectorXd::Constant(1, z0);
  o.initial_qd = Eigen::VectorXd::Constant(1, -v0);
  ControllerSettings none;
  none.type = "none";
  const PiecewisePolynomial hold = PiecewisePolynomial::constant(Eigen::VectorXd::Zero(1), 0.0, T);
  const SimulationResult sim = simulate(r, *make_controller(none, r), hold, time_grid(0.0, T, 0.01), o);
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  const double leaves = z0 / v0 + M_PI * std::sqrt(m / K);
  INFO(sim.summary.brief_report());
  CHECK(sim.summary.contact_losses == 1);
  // The contact force's kinks are integration restarts, not steps the error test rejects: at most the first step
  // after each of the three starts (t = 0, contact made, contact broken) is retried (17 when the force is switched
  // by the state inside the steps instead).
  CHECK(sim.summary.error_test_failures <= 3);
  CHECK(sim.log.q.back()[0] == Approx(v0 * (T - leaves)).epsilon(1e-8));
  CHECK(sim.log.qd.back()[0] == Approx(v0).epsilon(1e-8));
  for (std::size_t k = 0; k < sim.log.t.size(); ++k) {
    if (sim.log.distance[k] >= 0.0) CHECK(sim.log.force[k].norm() == 0.0);
  }
}

TEST_CASE("hybrid control of the two-link arm against a rigid wall: both errors below 1e-6, the multiplier equal "
          "to the force recovered from the torques",
          "[simulate][force]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  Environment wall;  // x = 1.2, free space at x < 1.2
  wall.type = Environment::Type::kRigidPlane;
  wall.point = Eigen::Vector3d(1.2, 0, 0);
  wall.normal = -Eigen::Vector3d::UnitX();
  wall.desired_force = 5.0;
  wall.force_ramp = 0.2;
  const ToolPath path = quintic_line(Eigen::Vector3d(1.2, 0.3, 0), Eigen::Vector3d(1.2, 0.9, 0), 1.0);
  const PiecewisePolynomial desired =
      along_tool_path(r, path, Eigen::Vector2d(-0.5, 1.5), Eigen::Matrix3d::Identity(), {0, 1}, 1.5, 0.001);
  const auto controller = make_controller(hybrid_constrained(2, wall.normal), r);
  SimulationOptions o = accurate(wall);
  const SimulationResult sim = simulate(r, *controller, desired, time_grid(0.0, 1.5, 0.002), o);
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  INFO(sim.summary.brief_report());
  CHECK(sim.summary.max_error.maxCoeff() < 1e-6);
  CHECK(sim.summary.force_max_error < 1e-6);
  CHECK(sim.summary.max_drift < 1e-9);
  check_multiplier_is_the_recovered_force(r, wall.normal, sim.log, 1e-8);

  SECTION("from a start off the desired motion (on the wall) both errors decay") {
    o.initial_q = two_link_posture(r, 1.2, 0.4);
    const SimulationResult off = simulate(r, *controller, desired, time_grid(0.0, 4.0, 0.01), o);
    REQUIRE(off.summary.termination == Termination::kSuccess);
    CHECK((off.log.q_desired.front() - off.log.q.front()).norm() > 0.05);
    CHECK((off.log.q_desired.back() - off.log.q.back()).norm() < 1e-6);
    CHECK(std::abs(off.log.multiplier.back() - wall.desired_force) < 1e-6);
  }
}

TEST_CASE("hybrid control of the PUMA 560 drawing a line on a rigid table while pressing 10 N: errors below 1e-6",
          "[simulate][force]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  Eigen::VectorXd seed(6);
  seed << 0, 0.7, -2.6, 0, 0.4, 0;
  const Eigen::Isometry3d start = forward_kinematics(r, seed);
  Environment table;
  table.type = Environment::Type::kRigidPlane;
  table.point = start.translation();
  table.normal = Eigen::Vector3d::UnitZ();
  table.desired_force = 10.0;
  table.force_ramp = 0.3;
  const Eigen::Vector3d from = start.translation(), to = from + Eigen::Vector3d(0.0, 0.2, 0.0);
  const PiecewisePolynomial desired =
      along_tool_path(r, quintic_line(from, to, 1.5), seed, start.linear(), {0, 1, 2, 3, 4, 5}, 2.0, 0.002);
  const auto controller = make_controller(hybrid_constrained(6, table.normal), r);
  const SimulationResult sim = simulate(r, *controller, desired, time_grid(0.0, 2.0, 0.005), accurate(table));
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  INFO(sim.summary.brief_report());
  CHECK(sim.summary.max_error.maxCoeff() < 1e-6);
  CHECK(sim.summary.force_max_error < 1e-6);
  CHECK(sim.summary.free_max_error < 1e-6);
  CHECK(sim.summary.max_drift < 1e-9);
  check_multiplier_is_the_recovered_force(r, table.normal, sim.log, 1e-7);
}

TEST_CASE("impedance control: the tool obeys M_d e'' + D_d e' + K_d e = F against a compliant wall, its energy never "
          "increasing",
          "[simulate][force]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  Environment wall = floor_at_zero(5e3, 10.0);
  wall.point = Eigen::Vector3d(1.2, 0, 0);
  wall.normal = -Eigen::Vector3d::UnitX();
  wall.friction = 0.3;
  // Hold a target 5 cm behind the wall; start 10 cm in front of it.
  const Eigen::VectorXd inside = two_link_posture(r, 1.25, 0.5), outside = two_link_posture(r, 1.1, 0.6);
  ControllerSettings s;
  s.type = "impedance";
  s.task_axes = {0, 1};
  s.kp = Eigen::Vector2d(400.0, 400.0);  // K_d [N/m]
  s.kv = Eigen::Vector2d(40.0, 40.0);    // D_d [N s/m]
  s.impedance_mass = Eigen::Vector2d(2.0, 2.0);
  s.surface_normal = wall.normal;
  SimulationOptions o = accurate(wall);
  o.initial_q = outside;
  const PiecewisePolynomial hold = PiecewisePolynomial::constant(inside, 0.0, 3.0);
  const SimulationResult sim = simulate(r, *make_controller(s, r), hold, time_grid(0.0, 3.0, 0.002), o);
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  const Eigen::Vector3d x_d = forward_kinematics(r, inside).translation();
  double worst = 0.0, previous_energy = INFINITY, increase = 0.0;
  for (std::size_t k = 0; k < sim.log.t.size(); ++k) {
    const TaskState tool = task_state(r, {0, 1}, sim.log.q[k], sim.log.qd[k]);
    const Eigen::Vector2d e = tool.x - x_d.head<2>(), edot = tool.xd;
    const Eigen::Vector2d xdd = tool.J * sim.log.qdd[k] + tool.Jdot * sim.log.qd[k];
    const Eigen::Vector2d F = sim.log.force[k].head<2>();
    const Eigen::Vector2d residual = 2.0 * xdd + 40.0 * edot + 400.0 * e - F;
    worst = std::max(worst, residual.norm());
    const double penetration = std::max(-sim.log.distance[k], 0.0);
    const double energy =
        edot.squaredNorm() + 200.0 * e.squaredNorm() + 0.5 * wall.stiffness * penetration * penetration;
    increase = std::max(increase, energy - previous_energy);
    previous_energy = energy;
  }
  INFO(sim.summary.brief_report());
  CHECK(worst < 1e-6);
  CHECK(increase < 1e-9);
  // At rest the two springs are in series: K_d e = F with F = K penetration.
  const double e_end = forward_kinematics(r, sim.log.q.back()).translation().x() - x_d.x();
  CHECK(sim.log.force.back().x() == Approx(400.0 * e_end).epsilon(1e-6));
  CHECK(-sim.log.force.back().x() == Approx(400.0 * 0.05 * 5e3 / (5e3 + 400.0)).epsilon(1e-5));
}

TEST_CASE("selection-matrix hybrid control on a compliant plane: the force reaches F_d, the tool tracks along the "
          "plane",
          "[simulate][force]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  Environment wall = floor_at_zero(2e4, 50.0);
  wall.point = Eigen::Vector3d(1.2, 0, 0);
  wall.normal = -Eigen::Vector3d::UnitX();
  wall.friction = 0.2;
  wall.desired_force = 8.0;
  wall.force_ramp = 0.2;
  const ToolPath path = quintic_line(Eigen::Vector3d(1.2, 0.3, 0), Eigen::Vector3d(1.2, 0.9, 0), 1.0);
  const PiecewisePolynomial desired =
      along_tool_path(r, path, Eigen::Vector2d(-0.5, 1.5), Eigen::Matrix3d::Identity(), {0, 1}, 1.0, 0.001);
  ControllerSettings s;
  s.type = "hybrid-selection";
  s.task_axes = {0, 1};
  s.kp = Eigen::Vector2d(2000.0, 2000.0);
  s.kv = Eigen::Vector2d(100.0, 100.0);
  s.force_gain = 1.0;
  s.force_integral_gain = 20.0;
  s.surface_normal = wall.normal;
  const SimulationResult sim =
      simulate(r, *make_controller(s, r), desired, time_grid(0.0, 4.0, 0.005), accurate(wall));
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  INFO(sim.summary.brief_report() << "; force error max " << sim.summary.force_max_error << " N, free error max "
                                  << sim.summary.free_max_error << " m");
  CHECK(sim.summary.contact_losses == 0);
  CHECK(std::abs(sim.log.force.back().x() + 8.0) < 1e-4);
  CHECK(std::abs(sim.log.force.back().y()) <= 0.2 * 8.0 * (1 + 1e-9));  // friction within its cone
  const double y_end = forward_kinematics(r, sim.log.q.back()).translation().y();
  CHECK(std::abs(y_end - 0.9) < 1e-3);
  CHECK(sim.summary.free_max_error < 0.02);
}

TEST_CASE("environment and force controller settings are checked", "[simulate][force]") {
  const Robot r = load_shipped_robot("twolink.yaml");
  Environment e = floor_at_zero(-1.0, 0.0);
  CHECK_THROWS_WITH(e.validate(), Contains("simulate.environment.stiffness = -1"));
  e = floor_at_zero(1e3, 0.0);
  e.normal = Eigen::Vector3d(0, 0, 2);
  CHECK_THROWS_WITH(e.validate(), Contains("normal"));
  ControllerSettings s;
  s.type = "hybrid-selection";
  s.task_axes = {0, 1};
  s.kp = s.kv = Eigen::Vector2d(1, 1);
  s.surface_normal = Eigen::Vector3d::UnitZ();  // not in the arm's x-y task plane
  CHECK_THROWS_WITH(make_controller(s, r), Contains("along the task axes"));
  s.surface_normal = Eigen::Vector3d::UnitX();
  s.force_gain = -1.0;
  CHECK_THROWS_WITH(make_controller(s, r), Contains("kf = -1"));
  s.force_gain = 0.0;
  s.type = "impedance";
  s.impedance_mass = Eigen::Vector2d(1.0, 0.0);
  CHECK_THROWS_WITH(make_controller(s, r), Contains("mass[1] = 0"));
}

TEST_CASE("the log CSV carries the contact force, its desired value, the distance and lambda", "[simulate][force]") {
  const Robot r = slider(1.0, Eigen::Vector3d::Zero());
  Environment plane;
  plane.type = Environment::Type::kRigidPlane;
  plane.desired_force = 3.0;
  ControllerSettings s = hybrid_constrained(1, plane.normal);
  const PiecewisePolynomial hold = PiecewisePolynomial::constant(Eigen::VectorXd::Zero(1), 0.0, 0.1);
  const SimulationResult sim = simulate(r, *make_controller(s, r), hold, time_grid(0.0, 0.1, 0.05), accurate(plane));
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  const std::string csv = io::log_csv(sim.log);
  CHECK_THAT(csv.substr(0, csv.find('\n')),
             Contains(",e1,fx,fy,fz,fdx,fdy,fdz,distance,force_error,free_error,lambda"));
  CHECK(sim.log.multiplier.back() == Approx(3.0).epsilon(1e-9));
}
