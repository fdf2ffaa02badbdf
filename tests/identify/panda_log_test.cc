// A real identification log: the Franka Emika Panda of Gaz et al. (RA-L 2019), joint-torque sensors, 1 kHz
// (../shared/data/logs/panda_gaz2019, GPL-3.0: read by path, never copied; CMake builds this file only where it
// exists). Fit on t < 14 s, predict the unseen t >= 14 s.

#include <catch2/catch.hpp>

#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/identify/base_parameters.h"
#include "trajan/identify/derivative_estimation.h"
#include "trajan/identify/identifier.h"
#include "trajan/io/log_csv.h"
#include "trajan/io/robot_file.h"

using namespace trajan;

namespace {

const std::string kDir = TRAJAN_PANDA_LOG_DIR;

struct Split {
  IdentificationData fit, unseen;
};

// The whole log filtered and differentiated once, then split at 14 s.
Split panda_log() {
  const io::CsvTable table = io::load_csv(kDir + "/panda_traj1_1khz.csv", "the Panda log");
  const io::JointSamples s = io::read_joint_samples(table, false, false);
  Eigen::MatrixXd tau(s.t.size(), 7);
  for (int j = 0; j < 7; ++j) {
    const std::vector<double>& c = table.column("tau" + std::to_string(j + 1));
    for (std::size_t k = 0; k < c.size(); ++k) tau(static_cast<int>(k), j) = c[k];
  }
  const EstimatedStates e = estimate_derivatives(s.t, s.q, tau, FilterOptions{});
  int split = 0;
  while (e.t[split] < 14.0) ++split;
  const int rest = static_cast<int>(e.t.size()) - split;
  return {{e.q.topRows(split), e.qd.topRows(split), e.qdd.topRows(split), e.tau.topRows(split)},
          {e.q.bottomRows(rest), e.qd.bottomRows(rest), e.qdd.bottomRows(rest), e.tau.bottomRows(rest)}};
}

Eigen::MatrixXd torques(const Robot& r, const IdentificationData& d) {
  Eigen::MatrixXd tau(d.q.rows(), 7);
  for (int s = 0; s < d.q.rows(); ++s) {
    tau.row(s) = inverse_dynamics(r, d.q.row(s).transpose(), d.qd.row(s).transpose(), d.qdd.row(s).transpose()).transpose();
  }
  return tau;
}

Eigen::VectorXd rms(const Eigen::MatrixXd& e) { return (e.colwise().squaredNorm() / static_cast<double>(e.rows())).cwiseSqrt().transpose(); }

}  // namespace

TEST_CASE("Panda log (Gaz et al. 2019): 43 inertial base parameters, the identified file beats the nominal on unseen data",
          "[identify][panda]") {
  const Robot nominal = io::load_robot(kDir + "/panda_mdh.yaml");
  // Gaz et al. (2019), supplementary Table III: 43 inertial base parameters for the Panda's joint structure.
  const BaseParameters b = base_parameters(nominal);
  int inertial = 0;
  for (int k : b.independent) inertial += k % kParametersPerLink < 10;
  CHECK(inertial == 43);

  const Split log = panda_log();
  IdentificationOptions o;
  o.torque_offset = true;
  o.estimate_armature = false;  // link-side torque sensors: no rotor inertia in tau_J
  o.physically_consistent = true;
  const IdentificationResult r = identify(nominal, log.fit, o);
  INFO(r.summary.message);
  REQUIRE(r.summary.termination == Termination::kSuccess);
  for (int k = 0; k < r.base.size(); ++k) {
    INFO(r.base.names[k]);
    CHECK(std::isfinite(r.beta_std[k]) == r.excited[k]);  // the rotor inertias alone are kept, not estimated
  }
  CHECK(std::isfinite(r.summary.condition_number));
  // The written file (offsets included) reproduces the estimate on the unseen part.
  const Robot file = io::parse_robot_yaml(io::robot_yaml(r.identified), "identified.yaml");
  const Eigen::MatrixXd estimate = predicted_torques(nominal, r.base, r.beta, log.unseen, r.offset);
  const Eigen::MatrixXd from_file = torques(file, log.unseen);
  const Eigen::VectorXd deviation = rms(from_file - estimate).cwiseQuotient(rms(log.unseen.tau));
  const Eigen::VectorXd file_rms = rms(from_file - log.unseen.tau), nominal_rms = rms(torques(nominal, log.unseen) - log.unseen.tau);
  INFO("file vs estimate (of the torque RMS) " << deviation.transpose() << "\nfile RMS error " << file_rms.transpose()
                                               << "\nnominal RMS error " << nominal_rms.transpose());
  CHECK(deviation.maxCoeff() < 1e-6);
  for (int j = 0; j < 7; ++j) {
    INFO("joint " << j + 1 << ": offset " << file.links[j].torque_offset << ", viscous " << file.links[j].viscous
                  << ", coulomb " << file.links[j].coulomb);
    CHECK(file_rms[j] < nominal_rms[j]);
    CHECK(file_rms[j] < 0.25);  // N m, the sensors' noise is 0.06-0.16 N m
    CHECK(std::abs(file.links[j].torque_offset) < 0.3);
  }
  // Least squares: the estimate is not realisable on every joint; what the summary says of the file is its own.
  o.physically_consistent = false;
  const IdentificationResult ls = identify(nominal, log.fit, o);
  const Eigen::MatrixXd ls_estimate = predicted_torques(nominal, ls.base, ls.beta, log.fit, ls.offset);
  const Eigen::VectorXd ls_deviation = rms(torques(ls.identified, log.fit) - ls_estimate).cwiseQuotient(rms(log.fit.tau));
  for (int j = 0; j < 7; ++j) CHECK_THAT(ls.summary.file_deviation[j], Catch::Matchers::WithinAbs(ls_deviation[j], 1e-9));
}
