#include "trajan/simulate/stiffness_guarded_runge_kutta.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/robots.h"
#include "support/time_grid.h"
#include "trajan/control/controller.h"
#include "trajan/core/error.h"
#include "trajan/dynamics/forward_dynamics.h"
#include "trajan/profiles/quintic.h"
#include "trajan/simulate/simulator.h"

using Catch::Matchers::Contains;
using namespace trajan;
using namespace trajan::test;

namespace {

// y' = A y for a 2 x 2 A: the exact solution by the matrix exponential's eigen-decomposition is not needed, the
// cases below are a decay (diagonal) and a rotation.
StiffnessGuardedRungeKutta::Rate linear(const Eigen::Matrix2d& A) {
  return [A](double, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) { ydot = A * y; };
}

// The plain classic Runge-Kutta method, `steps` equal steps per control period, the torque held at each instant:
// the reference the issue names, written apart from the simulator.
std::vector<Eigen::VectorXd> fixed_step_reference(const Robot& plant, const Controller& controller,
                                                  const PiecewisePolynomial& desired, double period, int steps,
                                                  const std::vector<double>& log_times) {
  const int n = plant.num_joints();
  const RigidBodyModel model(plant);
  Eigen::VectorXd y(2 * n);
  y << desired_state(desired, 0.0).q, desired_state(desired, 0.0).qd;
  std::vector<Eigen::VectorXd> q{y.head(n)};
  const long periods = std::lround(log_times.back() / period);
  const long per_log = std::lround((log_times[1] - log_times[0]) / period);
  for (long k = 0; k < periods; ++k) {
    const Eigen::VectorXd tau = controller.torque(y.head(n), y.tail(n), Eigen::Vector3d::Zero(),
                                                  desired_state(desired, static_cast<double>(k) * period), {});
    auto f = [&](const Eigen::VectorXd& x) {
      Eigen::VectorXd r(2 * n);
      r << x.tail(n), forward_dynamics(model, x.head(n), x.tail(n), tau);
      return r;
    };
    const double h = period / steps;
    for (int s = 0; s < steps; ++s) {
      const Eigen::VectorXd k1 = f(y), k2 = f(y + 0.5 * h * k1), k3 = f(y + 0.5 * h * k2), k4 = f(y + h * k3);
      y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    if ((k + 1) % per_log == 0) q.push_back(y.head(n));
  }
  return q;
}

// y = (x, z): x' = -lambda (x - sin t) + cos t, z' = x, from (1, 0): x = sin t + exp(-lambda t),
// z = 1 - cos t + (1 - exp(-lambda t)) / lambda. The stiff part is (-lambda x, x), the rest (lambda sin t + cos t, 0).
struct StiffRelaxation final : StiffnessGuardedRungeKutta::StiffPart {
  double lambda;
  explicit StiffRelaxation(double l) : lambda(l) {}
  void freeze(const Eigen::VectorXd&) override {}
  void rate(const Eigen::VectorXd& y, Eigen::VectorXd& ydot) const override { ydot << -lambda * y[0], y[0]; }
  StiffnessGuardedRungeKutta::Rate full() const {
    return [l = lambda](double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
      ydot << -l * (y[0] - std::sin(t)) + std::cos(t), y[0];
    };
  }
};

double largest_gap(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  double gap = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) gap = std::max(gap, (a[k] - b[k]).cwiseAbs().maxCoeff());
  return gap;
}

ControllerSettings computed_torque(int n) {
  ControllerSettings s;
  s.kp = Eigen::VectorXd::Constant(n, 400.0);
  s.kv = Eigen::VectorXd::Constant(n, 40.0);
  return s;
}

// The PUMA 560 (Coulomb friction: stiff near rest) under computed torque held at 1 kHz.
struct PumaHeldAt1kHz {
  Robot plant = load_shipped_robot("puma560.yaml");
  std::unique_ptr<Controller> controller = make_controller(computed_torque(6), plant);

  SimulationResult run(const PiecewisePolynomial& desired, const std::vector<double>& t,
                       SimulationOptions::Method method) const {
    SimulationOptions options;
    options.control_rate = 1000.0;
    options.method = method;
    return simulate(plant, *controller, desired, t, options);
  }
  std::vector<Eigen::VectorXd> reference(const PiecewisePolynomial& desired, const std::vector<double>& t) const {
    return fixed_step_reference(plant, *controller, desired, 1e-3, 32, t);
  }
};

}  // namespace

TEST_CASE("Runge-Kutta periods: fourth order on a smooth motion, one step per period", "[simulate]") {
  Eigen::Matrix2d rotation;
  rotation << 0, 1, -1, 0;  // y = (cos t, -sin t)
  double previous_error = 0.0;
  for (const double period : {0.1, 0.05, 0.025}) {
    StiffnessGuardedRungeKutta rk(2, period, 1000);
    Eigen::VectorXd y = Eigen::Vector2d(1.0, 0.0);
    double t = 0.0;
    for (int k = 1; k <= std::lround(2.0 / period); ++k) REQUIRE(rk.advance(linear(rotation), t, k * period, y));
    const double error = (y - Eigen::Vector2d(std::cos(2.0), -std::sin(2.0))).norm();
    INFO("period " << period << ": error " << error << ", " << rk.steps() << " steps");
    CHECK(rk.steps() == std::lround(2.0 / period));  // h rho = h: never shortened
    if (previous_error > 0.0) CHECK(previous_error / error == Approx(16.0).epsilon(0.05));
    previous_error = error;
  }
}

TEST_CASE("Runge-Kutta periods: a stiff decay shortens the step to the bound and stays bounded", "[simulate]") {
  Eigen::Matrix2d decay = Eigen::Vector2d(-1e4, -1.0).asDiagonal();
  StiffnessGuardedRungeKutta rk(2, 1e-3, 100000);
  Eigen::VectorXd y = Eigen::Vector2d(1.0, 1.0);
  double t = 0.0;
  double largest_stiff_after = 0.0;  // |y0| once exp(-1e4 t) is below 1e-20
  for (int k = 1; k <= 100; ++k) {
    REQUIRE(rk.advance(linear(decay), t, k * 1e-3, y));
    if (k >= 5) largest_stiff_after = std::max(largest_stiff_after, std::abs(y[0]));
  }
  INFO(rk.steps() << " steps, " << rk.rejected_steps() << " rejected; stiff part up to " << largest_stiff_after);
  CHECK(t == 0.1);
  CHECK(std::abs(y[1] - std::exp(-0.1)) < 1e-12);
  // While it shows, every step keeps h 1e4 <= 0.125 (the first millisecond: at least 80 steps); once it has decayed
  // below what rho sees, the step grows and the mode is held at about rho^-2 = 1e-8 of the slow part (RK4 at
  // h = 1 ms multiplies it by |R(-10)| = 291 per step).
  CHECK(rk.steps() >= 80);
  CHECK(rk.steps() < 4000);
  CHECK(largest_stiff_after < 1e-6);
}

TEST_CASE("Runge-Kutta periods: a stiff period is split, the stiff part stepped alone, the rest trapezoidal",
          "[simulate]") {
  const double lambda = 1e4, period = 1e-3;
  StiffRelaxation stiff(lambda);
  StiffnessGuardedRungeKutta split(2, period, 100000, &stiff);
  StiffnessGuardedRungeKutta plain(2, period, 100000);
  Eigen::VectorXd y = Eigen::Vector2d(1.0, 0.0), x = y;
  double t = 0.0, s = 0.0, largest_error = 0.0;
  for (int k = 1; k <= 1000; ++k) {
    REQUIRE(split.advance(stiff.full(), t, k * period, y));
    REQUIRE(plain.advance(stiff.full(), s, k * period, x));
    const Eigen::Vector2d exact(std::sin(t) + std::exp(-lambda * t),
                                1.0 - std::cos(t) + (1.0 - std::exp(-lambda * t)) / lambda);
    largest_error = std::max(largest_error, (y - exact).cwiseAbs().maxCoeff());
  }
  INFO("split: " << split.split_periods() << " periods split, " << split.rate_evaluations() << " rates, "
                 << split.stiff_part_evaluations() << " stiff parts; plain: " << plain.rate_evaluations()
                 << " rates; largest error " << largest_error);
  CHECK(t == 1.0);
  CHECK(split.split_periods() == 1000);  // h lambda = 10 at every period: split from the first on
  CHECK(split.rate_evaluations() <= 4 + 2 * 1000);  // the first full step's trial, then two per period
  CHECK(split.stiff_part_evaluations() > 80 * 1000);  // h lambda <= 0.125 in the corrector pass
  // The rest's curvature lambda sin t against its chord: at most h^2 lambda / 8 = 1.25e-3, which x follows as
  // 1.25e-3 / lambda; z integrates the difference between the ends of a period, where the chord is exact.
  CHECK(largest_error < 2e-7);
  CHECK((y - x).cwiseAbs().maxCoeff() < 2e-7);
}

TEST_CASE("Runge-Kutta periods: failures say why and where", "[simulate]") {
  Eigen::Matrix2d decay = Eigen::Vector2d(-1e6, -1.0).asDiagonal();
  StiffnessGuardedRungeKutta rk(2, 1e-3, 50);
  Eigen::VectorXd y = Eigen::Vector2d(1.0, 1.0);
  double t = 0.0;
  CHECK_FALSE(rk.advance(linear(decay), t, 1e-3, y));
  CHECK_THAT(rk.failure(), Contains("more than max_steps = 50 steps"));
  CHECK(t < 1e-3);

  StiffnessGuardedRungeKutta blow_up(1, 1e-3, 50);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  t = 0.0;
  const auto nan_after = [](double s, const Eigen::VectorXd& v, Eigen::VectorXd& r) {
    r = s > 2e-3 ? Eigen::VectorXd::Constant(1, std::nan("")) : v;
  };
  CHECK_FALSE(blow_up.advance(nan_after, t, 5e-3, x));
  CHECK_THAT(blow_up.failure(), Contains("not finite"));
  CHECK(t == Approx(2e-3));
  CHECK(std::isfinite(x[0]));
}

TEST_CASE("rk4 sampled-data simulation agrees with a fixed-step RK4 reference within 1e-8 rad", "[simulate]") {
  // Starting and ending at rest.
  const PumaHeldAt1kHz puma;
  Eigen::VectorXd from(6), to(6);
  from << 0, 0.8, -3.1, 0, 0.8, 0;
  to << 1.5, 0.5, -2.5, 0.5, -0.5, 3.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  const PiecewisePolynomial desired = quintic(from, to, zero, zero, zero, zero, 2.0);
  const std::vector<double> t = time_grid(0.0, 2.5, 0.01);
  const SimulationResult run = puma.run(desired, t, SimulationOptions::Method::kRungeKutta4);
  INFO(run.summary.brief_report());
  REQUIRE(run.summary.termination == Termination::kSuccess);
  const std::vector<Eigen::VectorXd> reference = puma.reference(desired, t);
  REQUIRE(reference.size() == t.size());
  const double gap = largest_gap(run.log.q, reference);
  INFO("largest gap to the reference " << gap << " rad");
  CHECK(gap < 1e-8);  // measured 1.9e-10
  CHECK(run.summary.split_periods > 0);  // near rest the friction's stiff part is split off
  // BDF on the same hold agrees to its tolerances.
  const double bdf_gap = largest_gap(puma.run(desired, t, SimulationOptions::Method::kBdf).log.q, reference);
  INFO("BDF's gap " << bdf_gap << " rad");
  CHECK(bdf_gap < 1e-5);  // measured 1.6e-6 at rtol 1e-8, atol 1e-10
}

TEST_CASE("rk4 split periods: a joint reversing while the others move agrees with the reference", "[simulate]") {
  // Joint 1 ends at -1 rad/s: it turns back near t = 1.48 s, its friction stiff while the other joints move about
  // 5e-4 rad per period (the slow part's chord then carries M(q)'s change).
  const PumaHeldAt1kHz puma;
  Eigen::VectorXd from(6), to(6), end_speed = Eigen::VectorXd::Constant(6, 0.5);
  from << 0, 0.8, -3.1, 0, 0.8, 0;
  to << 0.5, 0.5, -2.5, 0.5, -0.5, 1.0;
  end_speed[0] = -1.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  const PiecewisePolynomial desired = quintic(from, to, zero, end_speed, zero, zero, 2.0);
  const std::vector<double> t = time_grid(0.0, 2.0, 0.01);
  const SimulationResult run = puma.run(desired, t, SimulationOptions::Method::kAutomatic);
  INFO(run.summary.brief_report());
  REQUIRE(run.summary.termination == Termination::kSuccess);
  const double gap = largest_gap(run.log.q, puma.reference(desired, t));
  INFO("largest gap to the reference " << gap << " rad");
  CHECK(gap < 1e-8);  // measured 8.0e-9 (the same against 256 steps per period; 2.6e-8 at a bound of 0.25)
  CHECK(run.summary.split_periods > 0);
}

TEST_CASE("rk4 integrates the controller's own states (adaptive computed torque) as BDF does", "[simulate]") {
  const Robot plant = load_shipped_robot("twolink.yaml");
  ControllerSettings s = computed_torque(2);
  s.type = "adaptive-computed-torque";
  const auto controller = make_controller(s, plant);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  const PiecewisePolynomial desired = quintic(zero, Eigen::Vector2d(1.0, -0.5), zero, zero, zero, zero, 2.0);
  SimulationOptions options;
  options.control_rate = 500.0;
  options.initial_q = Eigen::Vector2d(0.05, 0.0);
  options.method = SimulationOptions::Method::kRungeKutta4;
  const std::vector<double> t = time_grid(0.0, 2.0, 0.02);
  const SimulationResult a = simulate(plant, *controller, desired, t, options);
  options.method = SimulationOptions::Method::kBdf;
  const SimulationResult b = simulate(plant, *controller, desired, t, options);
  REQUIRE(a.summary.termination == Termination::kSuccess);
  REQUIRE(b.summary.termination == Termination::kSuccess);
  double gap = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    gap = std::max(gap, (a.log.q[k] - b.log.q[k]).cwiseAbs().maxCoeff());
    gap = std::max(gap, (a.log.controller_states[k] - b.log.controller_states[k]).cwiseAbs().maxCoeff());
  }
  INFO("largest gap " << gap);
  CHECK(gap < 1e-6);
  CHECK(a.log.controller_states.back().size() > 0);
}

TEST_CASE("rk4 needs a zero-order hold and no compliant contact", "[simulate]") {
  SimulationOptions o;
  o.method = SimulationOptions::Method::kRungeKutta4;
  CHECK_THROWS_WITH(o.validate(2), Contains("give simulate.control_rate"));
  o.control_rate = 1000.0;
  o.environment.type = Environment::Type::kCompliantPlane;
  CHECK_THROWS_WITH(o.validate(2), Contains("compliant plane"));
}

TEST_CASE("the automatic method: RK4 for a hold in free space, BDF otherwise", "[simulate]") {
  SimulationOptions o;
  CHECK(o.resolved_method() == SimulationOptions::Method::kBdf);  // continuous control
  o.control_rate = 1000.0;
  CHECK(o.resolved_method() == SimulationOptions::Method::kRungeKutta4);
  o.environment.type = Environment::Type::kRigidPlane;
  CHECK(o.resolved_method() == SimulationOptions::Method::kBdf);
  o.method = SimulationOptions::Method::kAdams;
  CHECK(o.resolved_method() == SimulationOptions::Method::kAdams);
}
