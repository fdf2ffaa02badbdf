#include <catch2/catch.hpp>
#include <algorithm>
#include <random>

#include "support/robots.h"
#include "trajan/dynamics/inertial_parameters.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/identify/derivative_estimation.h"
#include "trajan/identify/excitation.h"
#include "trajan/identify/identifier.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/text_file.h"
#include "trajan/profiles/hermite_spline.h"
#include "trajan/simulate/simulator.h"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

namespace {

// The two-link arm with friction, rotor inertia and links of some thickness (inertia about the COM inside the
// triangle inequality, so the true pseudo-inertias are strictly positive definite), so that every kind of parameter
// is there to find.
Robot true_robot() {
  Robot r = load_shipped_robot("twolink.yaml");
  r.links[0].viscous = 0.8, r.links[0].coulomb = 0.5, r.links[0].armature = 0.05;
  r.links[1].viscous = 0.3, r.links[1].coulomb = 0.2, r.links[1].armature = 0.02;
  for (Link& l : r.links) l.inertia = Eigen::Vector3d(0.02, 0.03, 0.04).asDiagonal();
  return r;
}

// What the user believes: masses 20 % high, no friction.
Robot nominal_robot() {
  Robot r = true_robot();
  for (Link& l : r.links) l.mass *= 1.2, l.viscous = l.coulomb = l.armature = 0.0;
  return r;
}

// A log of an exciting motion (sums of sines, a few per joint, each joint at its own frequencies), at `rate` Hz
// for `duration` s.
IdentificationData exciting_log(const Robot& r, double rate, double duration, double phase, std::vector<double>* t = nullptr) {
  const int samples = static_cast<int>(duration * rate) + 1, n = r.num_joints();
  IdentificationData d{Eigen::MatrixXd(samples, n), Eigen::MatrixXd(samples, n), Eigen::MatrixXd(samples, n),
                       Eigen::MatrixXd(samples, n)};
  const double w[3] = {2.0 * M_PI * 0.2, 2.0 * M_PI * 0.5, 2.0 * M_PI * 1.1};
  for (int s = 0; s < samples; ++s) {
    const double time = s / rate;
    if (t) t->push_back(time);
    for (int i = 0; i < n; ++i) {
      double q = 0.0, qd = 0.0, qdd = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double a = 0.8 / (k + 1 + (i % 2)), wk = w[k] * (1.0 + 0.17 * (i / 2)), x = wk * time + phase * (k + 1) + i;
        q += a * std::sin(x), qd += a * wk * std::cos(x), qdd -= a * wk * wk * std::sin(x);
      }
      d.q(s, i) = q, d.qd(s, i) = qd, d.qdd(s, i) = qdd;
    }
    d.tau.row(s) = inverse_dynamics(r, d.q.row(s).transpose(), d.qd.row(s).transpose(), d.qdd.row(s).transpose()).transpose();
  }
  return d;
}

// The PUMA 560 as the issue's user has it: no friction or rotor inertia, and a 2.5 kg payload on the flange.
Robot puma_with_payload() {
  Robot r = rigid(load_shipped_robot("puma560.yaml"));
  Link& flange = r.links.back();
  const double payload = 2.5;
  const Eigen::Vector3d at(0.01, -0.02, 0.12);
  const double m = flange.mass + payload;
  const Eigen::Vector3d com = (flange.mass * flange.com + payload * at) / m;
  const auto shift = [](double mass, const Eigen::Vector3d& d) {
    return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  flange.inertia += shift(flange.mass, flange.com - com) + shift(payload, at - com) +
                    Eigen::Vector3d(2e-3, 2e-3, 1e-3).asDiagonal().toDenseMatrix();
  flange.mass = m, flange.com = com;
  return r;
}

// Per joint, the RMS of a - b relative to the RMS of b.
Eigen::VectorXd relative_rms_per_joint(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return ((a - b).colwise().norm().array() / b.colwise().norm().array().max(1e-300)).transpose();
}

// The torques of a robot (file) along a log's motion.
Eigen::MatrixXd robot_torques(const Robot& r, const IdentificationData& d) {
  Eigen::MatrixXd tau(d.q.rows(), d.q.cols());
  for (int s = 0; s < d.q.rows(); ++s) {
    tau.row(s) = inverse_dynamics(r, d.q.row(s).transpose(), d.qd.row(s).transpose(), d.qdd.row(s).transpose()).transpose();
  }
  return tau;
}

void add_noise(IdentificationData& d, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (int s = 0; s < d.tau.rows(); ++s) {
    for (int j = 0; j < d.tau.cols(); ++j) d.tau(s, j) += noise(rng);
  }
}

double relative_rms(const Eigen::MatrixXd& predicted, const Eigen::MatrixXd& measured) {
  return std::sqrt((predicted - measured).squaredNorm() / measured.squaredNorm());
}

}  // namespace

TEST_CASE("base parameters: Y pi = Y_B beta at random states", "[identify]") {
  const Robot r = load_shipped_robot("puma560.yaml");
  const BaseParameters b = base_parameters(r);
  INFO(b.size() << " base parameters of the PUMA 560");
  CHECK(b.size() < kParametersPerLink * 6);
  std::mt19937 rng(1901);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_vector(rng, 6, 2.0), qd = random_vector(rng, 6, 1.0), qdd = random_vector(rng, 6, 3.0);
    const Eigen::MatrixXd Y = regressor(r, q, qd, qdd);
    const Eigen::VectorXd pi = parameter_vector(r);
    CHECK((b.regressor(Y) * b.of(pi) - Y * pi).norm() < 1e-10 * std::max(1.0, (Y * pi).norm()));
  }
}

TEST_CASE("base parameters of the PUMA 560: Gautier's 36 rigid-body ones, a clear rank gap, no huge coefficients",
          "[identify]") {
  // Gautier (1991) and Khalil & Dombre (2002, the 6R arm with the PUMA's joint structure): 36 rigid-body base
  // parameters, of which the first link keeps only its inertia about the joint axis. Beside them every joint's
  // viscous and Coulomb friction, and the armatures of joints 3-6: Ia1 is grouped with link 1's inertia about its
  // axis, and Ia2 with link 2's (joint 2 is perpendicular to joint 1, so Izz2 loads joint 2 alone, like the rotor).
  const Robot r = load_shipped_robot("puma560.yaml");
  const BaseParameters b = base_parameters(r);
  const std::vector<std::string> names = parameter_names(6);
  int rigid = 0, friction = 0, armature = 0;
  for (int k : b.independent) {
    const int within = k % kParametersPerLink;
    (within < 10 ? rigid : within < 12 ? friction : armature) += 1;
  }
  INFO("pivots: smallest kept " << b.smallest_pivot << ", largest dropped " << b.largest_dropped_pivot);
  CHECK(rigid == 36);
  CHECK(friction == 12);
  CHECK(armature == 4);
  CHECK(b.smallest_pivot > 1e-6);
  CHECK(b.largest_dropped_pivot < 1e-13);
  // Every coefficient is a product of the arm's lengths (below 1 m) and small integers.
  for (int i = 0; i < b.size(); ++i) {
    INFO(b.names[i]);
    CHECK(b.K.row(i).cwiseAbs().maxCoeff() < 3.0);
  }
}

TEST_CASE("noise-free log with velocities and accelerations: base parameters to 1e-6", "[identify]") {
  const IdentificationData log = exciting_log(true_robot(), 200.0, 10.0, 0.0);
  const IdentificationResult result = identify(nominal_robot(), log, {});
  INFO(result.summary.message);
  REQUIRE(result.summary.termination == Termination::kSuccess);
  const Eigen::VectorXd truth = result.base.of(parameter_vector(true_robot()));
  for (int k = 0; k < result.base.size(); ++k) {
    INFO(result.base.names[k]);
    CHECK_THAT(result.beta[k], WithinAbs(truth[k], 1e-6 * std::max(1.0, std::abs(truth[k]))));
  }
}

TEST_CASE("positions only: estimated derivatives predict a second trajectory within 1 % RMS", "[identify]") {
  std::vector<double> t;
  IdentificationData log = exciting_log(true_robot(), 500.0, 20.0, 0.0, &t);
  const EstimatedStates e = estimate_derivatives(t, log.q, log.tau, FilterOptions{});
  const IdentificationResult result = identify(nominal_robot(), {e.q, e.qd, e.qdd, e.tau}, {});
  REQUIRE(result.summary.termination == Termination::kSuccess);
  const IdentificationData second = exciting_log(true_robot(), 100.0, 10.0, 1.3);
  const double error = relative_rms(predicted_torques(nominal_robot(), result.base, result.beta, second), second.tau);
  INFO("relative RMS " << error);
  CHECK(error < 0.01);
}

TEST_CASE("noisy torques: estimates within 3 standard deviations, residual RMS at the noise level", "[identify]") {
  IdentificationData log = exciting_log(true_robot(), 200.0, 30.0, 0.0);
  std::mt19937 rng(2001);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int s = 0; s < log.tau.rows(); ++s) {
    for (int j = 0; j < 2; ++j) log.tau(s, j) += noise(rng);
  }
  const IdentificationResult result = identify(nominal_robot(), log, {});
  const Eigen::VectorXd truth = result.base.of(parameter_vector(true_robot()));
  for (int k = 0; k < result.base.size(); ++k) {
    INFO(result.base.names[k] << ": " << result.beta[k] << " +- " << result.beta_std[k] << ", truth " << truth[k]);
    CHECK(std::abs(result.beta[k] - truth[k]) < 3.0 * result.beta_std[k]);
  }
  for (int j = 0; j < 2; ++j) CHECK_THAT(result.summary.residual_rms[j], WithinRel(0.05, 0.1));
}

TEST_CASE("outliers: the robust loss beats plain least squares", "[identify]") {
  IdentificationData log = exciting_log(true_robot(), 200.0, 20.0, 0.0);
  std::mt19937 rng(2101);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < log.tau.rows(); ++s) {
    for (int j = 0; j < 2; ++j) log.tau(s, j) += noise(rng) + (u(rng) < 0.03 ? 20.0 : 0.0);  // 3 % corrupted
  }
  const Eigen::VectorXd truth = base_parameters(nominal_robot()).of(parameter_vector(true_robot()));
  IdentificationOptions huber;
  huber.loss = IdentificationOptions::Loss::kHuber;
  const double plain = (identify(nominal_robot(), log, {}).beta - truth).norm();
  const double robust = (identify(nominal_robot(), log, huber).beta - truth).norm();
  INFO("parameter error: least squares " << plain << ", Huber " << robust);
  CHECK(robust < 0.2 * plain);
}

TEST_CASE("physically consistent mode: positive definite pseudo-inertias, the same torques", "[identify]") {
  const IdentificationData log = exciting_log(true_robot(), 200.0, 10.0, 0.0);
  IdentificationOptions consistent;
  consistent.physically_consistent = true;
  const IdentificationResult a = identify(nominal_robot(), log, consistent);
  INFO(a.summary.message);
  REQUIRE(a.summary.termination == Termination::kSuccess);
  CHECK(physically_consistent(a.pi, 2));
  const IdentificationData second = exciting_log(true_robot(), 100.0, 5.0, 0.7);
  Eigen::MatrixXd predicted(second.q.rows(), 2);
  for (int s = 0; s < second.q.rows(); ++s) {
    predicted.row(s) = inverse_dynamics(a.identified, second.q.row(s).transpose(), second.qd.row(s).transpose(),
                                        second.qdd.row(s).transpose()).transpose();
  }
  CHECK(relative_rms(predicted, second.tau) < 1e-4);
  // The least-squares mode's robot file is consistent too, and reproduces its base parameters.
  const IdentificationResult b = identify(nominal_robot(), log, {});
  CHECK(physically_consistent(b.pi, 2));
  CHECK((b.base.of(b.pi) - b.beta).norm() < 1e-6 * b.beta.norm());
}

TEST_CASE("Butterworth sections have unit DC gain and -3 dB at the cut-off", "[identify]") {
  const auto sections = butterworth_sections(4, 10.0, 500.0);
  auto gain = [&](double f) {
    const std::complex<double> z = std::exp(std::complex<double>(0.0, 2.0 * M_PI * f / 500.0));
    std::complex<double> h = 1.0;
    for (const auto& s : sections) h *= (s[0] + s[1] / z + s[2] / (z * z)) / (1.0 + s[3] / z + s[4] / (z * z));
    return std::abs(h);
  };
  // The bilinear Butterworth: |H|^2 = 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2N)).
  for (double f : {0.0, 2.0, 10.0, 25.0, 50.0, 120.0}) {
    const double ratio = std::tan(M_PI * f / 500.0) / std::tan(M_PI * 10.0 / 500.0);
    CHECK_THAT(gain(f), WithinAbs(1.0 / std::sqrt(1.0 + std::pow(ratio, 8)), 1e-9));
  }
}

TEST_CASE("the identified robot file round-trips and reproduces the predicted torques", "[identify]") {
  const IdentificationData log = exciting_log(true_robot(), 200.0, 10.0, 0.0);
  const IdentificationResult r = identify(nominal_robot(), log, {});
  const Robot back = io::parse_robot_yaml(io::robot_yaml(r.identified), "identified.yaml");
  CHECK((parameter_vector(back) - r.pi).norm() < 1e-12 * r.pi.norm());
  const IdentificationData second = exciting_log(true_robot(), 50.0, 5.0, 0.4);
  const Eigen::MatrixXd predicted = predicted_torques(nominal_robot(), r.base, r.beta, second);
  for (int s = 0; s < second.q.rows(); ++s) {
    const Eigen::VectorXd tau = inverse_dynamics(back, second.q.row(s).transpose(), second.qd.row(s).transpose(),
                                                 second.qdd.row(s).transpose());
    CHECK((tau - predicted.row(s).transpose()).norm() < 1e-5 * std::max(1.0, tau.norm()));
  }
}

TEST_CASE("excitation: starts at rest, stays within the limits, improves the condition number", "[identify]") {
  Robot r = true_robot();
  for (Link& l : r.links) l.position_min = -2, l.position_max = 2, l.velocity_limit = 2, l.acceleration_limit = 8;
  ExcitationOptions o;
  o.max_evaluations = 400;
  const ExcitationResult e = design_excitation(r, o);
  INFO(e.message << ": condition " << e.initial_condition_number << " -> " << e.condition_number);
  CHECK(e.termination != Termination::kFailure);
  CHECK(e.condition_number < e.initial_condition_number);
  CHECK(e.max_limit_ratio <= 1.0 + 1e-6);
  Eigen::VectorXd q, qd, qdd, qddd;
  e.excitation.evaluate(0.0, q, qd, qdd, qddd);
  CHECK((q - e.excitation.q0).norm() < 1e-12);
  CHECK(qd.norm() < 1e-12);
  CHECK(qdd.norm() < 1e-12);
  // Jerk is the derivative of acceleration (finite differences).
  Eigen::VectorXd q1, qd1, qdd1, qddd1, q2, qd2, qdd2, qddd2;
  e.excitation.evaluate(1.3 + 1e-6, q1, qd1, qdd1, qddd1);
  e.excitation.evaluate(1.3 - 1e-6, q2, qd2, qdd2, qddd2);
  e.excitation.evaluate(1.3, q, qd, qdd, qddd);
  CHECK(((qdd1 - qdd2) / 2e-6 - qddd).norm() < 1e-5 * std::max(1.0, qddd.norm()));
  CHECK(((q1 - q2) / 2e-6 - qd).norm() < 1e-6 * std::max(1.0, qd.norm()));
}

TEST_CASE("torque offsets are estimated beside the parameters", "[identify]") {
  IdentificationData log = exciting_log(true_robot(), 200.0, 10.0, 0.0);
  log.tau.col(0).array() += 0.7;
  log.tau.col(1).array() -= 0.3;
  IdentificationOptions o;
  o.torque_offset = true;
  const IdentificationResult r = identify(nominal_robot(), log, o);
  CHECK_THAT(r.offset[0], WithinAbs(0.7, 1e-6));
  CHECK_THAT(r.offset[1], WithinAbs(-0.3, 1e-6));
  const Eigen::VectorXd truth = r.base.of(parameter_vector(true_robot()));
  CHECK((r.beta - truth).norm() < 1e-6 * truth.norm());
}

TEST_CASE("a noise-free log from the closed-loop simulator: base parameters to 1e-6", "[identify]") {
  // The plant tracks an exciting motion under computed torque; the log's q, qd, qdd and tau are the simulator's.
  const Robot plant = true_robot();
  std::vector<double> t;
  const IdentificationData reference = exciting_log(plant, 100.0, 10.0, 0.2, &t);
  std::vector<Eigen::VectorXd> q, qd, qdd;
  for (int s = 0; s < reference.q.rows(); ++s) {
    q.emplace_back(reference.q.row(s).transpose());
    qd.emplace_back(reference.qd.row(s).transpose());
    qdd.emplace_back(reference.qdd.row(s).transpose());
  }
  const PiecewisePolynomial desired = hermite_segments(2, t, q, qd, qdd);
  ControllerSettings settings;
  settings.kp = Eigen::Vector2d(400, 400);
  settings.kv = Eigen::Vector2d(40, 40);
  SimulationOptions options;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-12;
  const SimulationResult sim = simulate(plant, *make_controller(settings, nominal_robot()), desired, t, options);
  REQUIRE(sim.summary.termination == Termination::kSuccess);
  IdentificationData log{Eigen::MatrixXd(t.size(), 2), Eigen::MatrixXd(t.size(), 2), Eigen::MatrixXd(t.size(), 2),
                         Eigen::MatrixXd(t.size(), 2)};
  for (std::size_t s = 0; s < t.size(); ++s) {
    const int r = static_cast<int>(s);
    log.q.row(r) = sim.log.q[s].transpose(), log.qd.row(r) = sim.log.qd[s].transpose();
    log.qdd.row(r) = sim.log.qdd[s].transpose(), log.tau.row(r) = sim.log.tau[s].transpose();
  }
  const IdentificationResult result = identify(nominal_robot(), log, {});
  const Eigen::VectorXd truth = result.base.of(parameter_vector(plant));
  for (int k = 0; k < result.base.size(); ++k) {
    INFO(result.base.names[k]);
    CHECK_THAT(result.beta[k], WithinAbs(truth[k], 1e-6 * std::max(1.0, std::abs(truth[k]))));
  }
}

TEST_CASE("PUMA 560 with a payload, positions and noisy torques at 200 Hz: the robot file reproduces the estimate",
          "[identify]") {
  // The issue's case: the nominal file has friction and armature, the true robot has neither but carries a payload;
  // then the same robot with half the nominal friction.
  const Robot nominal = load_shipped_robot("puma560.yaml");
  for (const bool with_friction : {false, true}) {
  Robot truth = puma_with_payload();
  for (int j = 0; with_friction && j < 6; ++j) {
    truth.links[j].viscous = 0.5 * nominal.links[j].viscous, truth.links[j].coulomb = 0.5 * nominal.links[j].coulomb;
  }
  std::vector<double> t;
  IdentificationData log = exciting_log(truth, 200.0, 30.0, 0.0, &t);
  add_noise(log, 0.05, 1601);
  const EstimatedStates e = estimate_derivatives(t, log.q, log.tau, FilterOptions{});
  for (bool consistent : {false, true}) {
    INFO((with_friction ? "with friction" : "without friction"));
    IdentificationOptions o;
    o.physically_consistent = consistent;
    const IdentificationResult r = identify(nominal, {e.q, e.qd, e.qdd, e.tau}, o);
    INFO((consistent ? "--consistent: " : "least squares: ") << r.summary.message);
    REQUIRE(r.summary.termination == Termination::kSuccess);
    CHECK(r.beta_std.allFinite());
    CHECK(std::isfinite(r.summary.condition_number));
    CHECK(physically_consistent(r.pi, 6));
    // A second trajectory: the written file's torques against the base estimate's prediction.
    const IdentificationData second = exciting_log(truth, 100.0, 10.0, 1.1);
    const Robot file = io::parse_robot_yaml(io::robot_yaml(r.identified), "identified.yaml");
    const Eigen::MatrixXd estimate = predicted_torques(nominal, r.base, r.beta, second, r.offset);
    const Eigen::VectorXd file_error = relative_rms_per_joint(robot_torques(file, second), estimate);
    const Eigen::VectorXd estimate_error = relative_rms_per_joint(estimate, second.tau);
    const Eigen::VectorXd nominal_error = relative_rms_per_joint(robot_torques(nominal, second), second.tau);
    INFO("file vs estimate " << file_error.transpose() << "\nestimate vs truth " << estimate_error.transpose()
                             << "\nnominal vs truth " << nominal_error.transpose());
    CHECK(file_error.maxCoeff() < 0.01);
    CHECK(estimate_error.maxCoeff() < 0.05);
    // The file's friction is the log's: none (the nominal 0.2-9.5 N m s/rad and 0.6-26 N m gone), or half the
    // nominal (viscous and Coulomb friction trade off on a multi-sine with filtered accelerations: joint 1's come
    // out 3.9 and 11.2 for 2.9 and 13.0).
    for (int j = 0; j < 6; ++j) {
      INFO("joint " << j + 1 << ": viscous " << file.links[j].viscous << ", coulomb " << file.links[j].coulomb);
      const double share = with_friction ? 0.25 : 0.1;
      CHECK(std::abs(file.links[j].viscous - truth.links[j].viscous) < share * nominal.links[j].viscous + 0.05);
      CHECK(std::abs(file.links[j].coulomb - truth.links[j].coulomb) < share * nominal.links[j].coulomb + 0.05);
    }
  }
  }
}

TEST_CASE("noise-free PUMA 560 log: the robot file reproduces the estimate to 1e-6", "[identify]") {
  Robot truth = puma_with_payload();
  truth.links[1].viscous = 4.0, truth.links[2].coulomb = 3.0, truth.links[3].armature = 0.2;  // friction too
  const IdentificationData log = exciting_log(truth, 200.0, 20.0, 0.3);
  const Robot nominal = load_shipped_robot("puma560.yaml");
  const IdentificationResult r = identify(nominal, log, {});
  INFO(r.summary.message);
  REQUIRE(r.summary.termination == Termination::kSuccess);
  const Eigen::VectorXd beta_truth = r.base.of(parameter_vector(truth));
  CHECK((r.beta - beta_truth).norm() < 1e-6 * beta_truth.norm());
  const IdentificationData second = exciting_log(truth, 100.0, 10.0, 1.7);
  const Robot file = io::parse_robot_yaml(io::robot_yaml(r.identified), "identified.yaml");
  const Eigen::VectorXd error =
      relative_rms_per_joint(robot_torques(file, second), predicted_torques(nominal, r.base, r.beta, second));
  INFO("file vs estimate " << error.transpose());
  CHECK(error.maxCoeff() < 1e-6);
}

TEST_CASE("a joint the log does not move: its parameters are named, kept at the nominal values, the rest estimated",
          "[identify]") {
  Robot truth = puma_with_payload();
  IdentificationData log = exciting_log(truth, 200.0, 20.0, 0.3);
  log.q.col(5).setConstant(0.4), log.qd.col(5).setZero(), log.qdd.col(5).setZero();
  for (int s = 0; s < log.q.rows(); ++s) {
    log.tau.row(s) = inverse_dynamics(truth, log.q.row(s).transpose(), log.qd.row(s).transpose(), log.qdd.row(s).transpose()).transpose();
  }
  const Robot nominal = load_shipped_robot("puma560.yaml");
  const IdentificationResult r = identify(nominal, log, {});
  INFO(r.summary.message);
  REQUIRE(r.summary.termination == Termination::kSuccess);
  const std::vector<std::string> unexcited = unexcited_names(r);
  CHECK(!unexcited.empty());
  CHECK(r.summary.message.find("not excited by this log") != std::string::npos);
  const Eigen::VectorXd nominal_beta = r.base.of(parameter_vector(nominal));
  for (int k = 0; k < r.base.size(); ++k) {
    INFO(r.base.names[k] << " = " << r.beta[k] << " +- " << r.beta_std[k]);
    if (r.excited[k]) {
      CHECK(std::isfinite(r.beta_std[k]));
      CHECK(std::abs(r.beta[k]) < 1e3);
    } else {
      CHECK(std::isnan(r.beta_std[k]));
      CHECK(r.beta[k] == nominal_beta[k]);
    }
  }
  // Joint 6's own friction is among them: it never moves.
  CHECK(std::find(unexcited.begin(), unexcited.end(), "fv6") != unexcited.end());
  // The torques of this log are still reproduced exactly.
  CHECK(relative_rms(predicted_torques(nominal, r.base, r.beta, log), log.tau) < 1e-8);
}

TEST_CASE("torque offsets: estimated, stored in the robot file, used by the dynamics, kept when not estimated",
          "[identify]") {
  Robot truth = true_robot();
  truth.links[0].torque_offset = 0.7, truth.links[1].torque_offset = -0.3;
  const IdentificationData log = exciting_log(truth, 200.0, 10.0, 0.0);
  IdentificationOptions o;
  o.torque_offset = true;
  const IdentificationResult r = identify(nominal_robot(), log, o);
  CHECK_THAT(r.offset[0], WithinAbs(0.7, 1e-6));
  CHECK_THAT(r.offset[1], WithinAbs(-0.3, 1e-6));
  const Robot file = io::parse_robot_yaml(io::robot_yaml(r.identified), "identified.yaml");
  CHECK_THAT(file.links[0].torque_offset, WithinAbs(0.7, 1e-6));
  CHECK(relative_rms(robot_torques(file, log), log.tau) < 1e-6);
  // A nominal robot that carries the offsets: identification without --offset keeps them and fits the rest.
  Robot nominal = nominal_robot();
  nominal.links[0].torque_offset = 0.7, nominal.links[1].torque_offset = -0.3;
  const IdentificationResult kept = identify(nominal, log, {});
  CHECK(kept.identified.links[0].torque_offset == 0.7);
  CHECK(relative_rms(predicted_torques(nominal, kept.base, kept.beta, log, kept.offset), log.tau) < 1e-8);
  CHECK(relative_rms(robot_torques(kept.identified, log), log.tau) < 1e-6);
}

TEST_CASE("URDF robots: identified and written back as URDF that reproduces the estimate, nothing else lost",
          "[identify]") {
  // The Panda URDF (a fixed hand merged into link 7, <dynamics> with attributes urdfdom does not read).
  const std::string path = std::string(TRAJAN_SOURCE_DIR) + "/data/robots/panda.urdf";
  const std::string xml = io::read_text_file(path, "the robot file", io::kMaxDescriptionBytes);
  const Robot nominal = io::parse_robot_urdf(xml, path);
  Robot truth = nominal;
  truth.links[6].mass += 0.8;  // a payload
  truth.links[2].viscous = 0.4, truth.links[4].armature = 0.05, truth.links[1].torque_offset = -0.2;
  const IdentificationData log = exciting_log(truth, 200.0, 20.0, 0.2);
  IdentificationOptions o;
  o.torque_offset = true;
  const IdentificationResult r = identify(nominal, log, o);
  INFO(r.summary.message);
  REQUIRE(r.summary.termination == Termination::kSuccess);
  const std::string written = io::robot_urdf(r.identified, xml, path);
  const Robot back = io::parse_robot_urdf(written, "identified.urdf");
  const IdentificationData second = exciting_log(truth, 100.0, 5.0, 1.3);
  const Eigen::VectorXd error =
      relative_rms_per_joint(robot_torques(back, second), predicted_torques(nominal, r.base, r.beta, second, r.offset));
  INFO("file vs estimate " << error.transpose());
  CHECK(error.maxCoeff() < 1e-6);
  CHECK_THAT(back.links[1].torque_offset, WithinAbs(-0.2, 1e-6));
  // Kept: the hand and its frame, the non-standard <dynamics> attributes, the safety controllers, the comment.
  for (const char* kept : {"panda_hand", "panda_hand_tcp_joint", "mu_viscous=\"16\"", "safety_controller", "holdout copy",
                           "trajan:drive", "inertial merged into link panda_link7"}) {
    INFO(kept);
    CHECK(written.find(kept) != std::string::npos);
  }
  CHECK((back.tool.matrix() - nominal.tool.matrix()).norm() < 1e-12);
}

TEST_CASE("the URDF extension: armature and torque offset read back, bad values named", "[identify]") {
  const std::string xml = R"(<robot name="r" xmlns:trajan="urn:trajan"><link name="a"/><link name="b">
    <inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/><trajan:drive armature="0.25" torque_offset="-0.5"/></joint></robot>)";
  const Robot r = io::parse_robot_urdf(xml, "r.urdf");
  CHECK(r.links[0].armature == 0.25);
  CHECK(r.links[0].torque_offset == -0.5);
  std::string bad = xml;
  bad.replace(bad.find("0.25"), 4, "lots");
  CHECK_THROWS_WITH(io::parse_robot_urdf(bad, "r.urdf"),
                    Catch::Matchers::Contains("r.urdf: joint 'j1': trajan:drive armature 'lots' is not a number"));
}
