#include "trajan/identify/excitation.h"

#include <nlopt.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "trajan/core/error.h"
#include "trajan/dynamics/regressor.h"
#include "trajan/identify/base_parameters.h"

namespace trajan {
namespace {

struct Design {
  const Robot* robot;
  const ExcitationOptions* options;
  BaseParameters base;
  Eigen::VectorXd q0, range, vmax, amax;
  int evaluations = 0;
  // The best design within the limits seen so far: COBYLA may stop (at its evaluation bound) slightly outside.
  double best = INFINITY;
  std::vector<double> best_x;
};

int free_per_joint(int L) { return (L - 1) + (L - 2); }  // a_2..a_L, b_3..b_L

// Coefficients from the free variables: a_1 = -sum a_l (qd(0) = 0); b_1, b_2 from sum l b_l = 0 (qdd(0) = 0) and
// sum b_l / l = 0 (q(0) = q0).
Excitation excitation_of(const Design& d, const double* x) {
  const int n = d.robot->num_joints(), L = d.options->harmonics;
  Excitation e{d.q0, Eigen::MatrixXd::Zero(n, L), Eigen::MatrixXd::Zero(n, L), d.options->period};
  for (int i = 0; i < n; ++i) {
    const double* xi = x + i * free_per_joint(L);
    for (int l = 1; l < L; ++l) e.a(i, l) = xi[l - 1];
    for (int l = 2; l < L; ++l) e.b(i, l) = xi[L - 1 + l - 2];
    e.a(i, 0) = -e.a.row(i).tail(L - 1).sum();
    double s1 = 0.0, s2 = 0.0;  // sum over l >= 3 of l b_l and b_l / l
    for (int l = 2; l < L; ++l) s1 += (l + 1) * e.b(i, l), s2 += e.b(i, l) / (l + 1);
    // [1 2; 1 1/2] [b1; b2] = -[s1; s2]
    const double det = 0.5 - 2.0;
    e.b(i, 0) = (-s1 * 0.5 + 2.0 * s2) / det;
    e.b(i, 1) = (-s2 + s1) / det;
  }
  return e;
}

// The largest of |q - q0| / range, |qd| / vmax, |qdd| / amax over the grid.
double limit_ratio(const Design& d, const Excitation& e) {
  double worst = 0.0;
  Eigen::VectorXd q, qd, qdd, qddd;
  for (int k = 0; k < d.options->limit_samples; ++k) {
    e.evaluate(e.period * k / d.options->limit_samples, q, qd, qdd, qddd);
    worst = std::max({worst, ((q - d.q0).cwiseAbs().cwiseQuotient(d.range)).maxCoeff(),
                      (qd.cwiseAbs().cwiseQuotient(d.vmax)).maxCoeff(), (qdd.cwiseAbs().cwiseQuotient(d.amax)).maxCoeff()});
  }
  return worst;
}

double condition_number(const Design& d, const Excitation& e) {
  const int n = d.robot->num_joints(), r = d.base.size();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(r, r);
  Eigen::VectorXd q, qd, qdd, qddd;
  for (int k = 0; k < d.options->condition_samples; ++k) {
    e.evaluate(e.period * (k + 0.5) / d.options->condition_samples, q, qd, qdd, qddd);
    const Eigen::MatrixXd YB = d.base.regressor(regressor(*d.robot, q, qd, qdd));
    for (int j = 0; j < n; ++j) G.selfadjointView<Eigen::Lower>().rankUpdate(YB.row(j).transpose());
  }
  G = G.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(G).eigenvalues();
  return std::sqrt(eig.maxCoeff() / std::max(eig.minCoeff(), 1e-300));
}

double objective(unsigned, const double* x, double*, void* data) {
  Design& d = *static_cast<Design*>(data);
  ++d.evaluations;
  const Excitation e = excitation_of(d, x);
  const double c = condition_number(d, e);
  if (c < d.best && limit_ratio(d, e) <= 1.0) {
    d.best = c;
    d.best_x.assign(x, x + d.robot->num_joints() * free_per_joint(d.options->harmonics));
  }
  return std::log(c);  // the logarithm flattens the enormous values of nearly singular designs
}

double limits_constraint(unsigned, const double* x, double*, void* data) {
  const Design& d = *static_cast<Design*>(data);
  return limit_ratio(d, excitation_of(d, x)) - 1.0;
}

}  // namespace

void ExcitationOptions::validate() const {
  if (harmonics < 3 || harmonics > 20) throw InvalidInput("excite harmonics " + std::to_string(harmonics) + " must lie in [3, 20]");
  if (!(period > 0.0) || !std::isfinite(period)) throw InvalidInput("excite period must be positive");
  if (condition_samples < 10 || limit_samples < 50) throw InvalidInput("excite needs at least 10 condition and 50 limit samples");
  if (max_evaluations < 1 || !(max_wall_time > 0.0)) throw InvalidInput("excite needs positive evaluation and time bounds");
}

void Excitation::evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd,
                          Eigen::VectorXd& qddd) const {
  const int n = static_cast<int>(q0.size()), L = static_cast<int>(a.cols());
  const double w = 2.0 * M_PI / period;
  q = q0, qd = Eigen::VectorXd::Zero(n), qdd = Eigen::VectorXd::Zero(n), qddd = Eigen::VectorXd::Zero(n);
  for (int l = 1; l <= L; ++l) {
    const double wl = w * l, s = std::sin(wl * t), c = std::cos(wl * t);
    q += (a.col(l - 1) * s - b.col(l - 1) * c) / wl;
    qd += a.col(l - 1) * c + b.col(l - 1) * s;
    qdd += wl * (-a.col(l - 1) * s + b.col(l - 1) * c);
    qddd += wl * wl * (-a.col(l - 1) * c - b.col(l - 1) * s);
  }
}

TrajectorySamples Excitation::sample(double rate_hz, int periods) const {
  const int count = static_cast<int>(std::llround(periods * period * rate_hz)) + 1;
  const int n = static_cast<int>(q0.size());
  TrajectorySamples s;
  s.t.resize(count);
  for (auto& d : s.derivative) d.resize(count, n);
  Eigen::VectorXd q, qd, qdd, qddd;
  for (int k = 0; k < count; ++k) {
    s.t[k] = k / rate_hz;
    evaluate(s.t[k], q, qd, qdd, qddd);
    s.derivative[0].row(k) = q.transpose(), s.derivative[1].row(k) = qd.transpose();
    s.derivative[2].row(k) = qdd.transpose(), s.derivative[3].row(k) = qddd.transpose();
  }
  return s;
}

ExcitationResult design_excitation(const Robot& robot, const ExcitationOptions& options) {
  options.validate();
  const int n = robot.num_joints(), L = options.harmonics;
  Design d{&robot, &options, base_parameters(robot), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n),
           Eigen::VectorXd(n), 0, INFINITY, {}};
  for (int i = 0; i < n; ++i) {
    const Link& l = robot.links[i];
    if (!std::isfinite(l.velocity_limit) || !std::isfinite(l.acceleration_limit)) {
      throw InvalidInput("excite: joint " + std::to_string(i + 1) + " needs velocity and acceleration limits in the robot file");
    }
    const bool bounded = std::isfinite(l.position_min) && std::isfinite(l.position_max);
    d.q0[i] = bounded ? 0.5 * (l.position_min + l.position_max) : 0.0;
    d.range[i] = bounded ? 0.5 * (l.position_max - l.position_min) : M_PI;
    d.vmax[i] = l.velocity_limit, d.amax[i] = l.acceleration_limit;
  }
  // A random start, shrunk until it is within the limits.
  const int m = n * free_per_joint(L);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(m);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < free_per_joint(L); ++k) x[i * free_per_joint(L) + k] = 0.3 * d.vmax[i] * u(rng) / L;
  }
  for (int shrink = 0; shrink < 60 && limit_ratio(d, excitation_of(d, x.data())) > 0.9; ++shrink) {
    for (double& v : x) v *= 0.8;
  }
  ExcitationResult result;
  result.initial_condition_number = condition_number(d, excitation_of(d, x.data()));
  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(m));
  opt.set_min_objective(objective, &d);
  opt.add_inequality_constraint(limits_constraint, &d, 1e-9);
  opt.set_maxeval(options.max_evaluations);
  opt.set_maxtime(options.max_wall_time);
  opt.set_xtol_rel(1e-6);
  std::vector<double> step(m);
  for (int k = 0; k < m; ++k) step[k] = 0.1 * d.vmax[k / free_per_joint(L)] / L;
  opt.set_initial_step(step);
  double value = 0.0;
  try {
    const nlopt::result status = opt.optimize(x, value);
    result.termination = status == nlopt::MAXEVAL_REACHED || status == nlopt::MAXTIME_REACHED
                             ? Termination::kNoConvergence
                             : Termination::kSuccess;
    std::ostringstream m_;
    m_ << "NLopt COBYLA status " << static_cast<int>(status);
    result.message = m_.str();
  } catch (const std::exception& e) {
    result.termination = Termination::kFailure;
    result.message = std::string("NLopt COBYLA failed: ") + e.what();
  }
  if (!d.best_x.empty()) x = d.best_x;  // the best design within the limits (the start is one)
  result.excitation = excitation_of(d, x.data());
  result.max_limit_ratio = limit_ratio(d, result.excitation);
  result.condition_number = condition_number(d, result.excitation);
  result.evaluations = d.evaluations;
  if (result.max_limit_ratio > 1.0) {
    result.termination = Termination::kFailure;
    result.message += "; no design within the limits was found";
  }
  return result;
}

}  // namespace trajan
