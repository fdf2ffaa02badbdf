#include "trajan/robot/inverse_kinematics.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/robots.h"
#include "trajan/lie/so3.h"
#include "trajan/robot/kinematics.h"

namespace trajan {
namespace {

using Catch::Matchers::Contains;

// Uniform within the robot's joint limits (those that are finite; [-3, 3] otherwise).
Eigen::VectorXd random_within_limits(const Robot& robot, std::mt19937& rng) {
  Eigen::VectorXd q(robot.num_joints());
  for (int i = 0; i < q.size(); ++i) {
    const Link& l = robot.links[static_cast<std::size_t>(i)];
    std::uniform_real_distribution<double> u(std::isfinite(l.position_min) ? l.position_min : -3.0,
                                             std::isfinite(l.position_max) ? l.position_max : 3.0);
    q[i] = u(rng);
  }
  return q;
}

double rotation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return so3::log(a.linear() * b.linear().transpose()).norm();
}

TEST_CASE("IK: FK(IK(pose)) = pose to 1e-9 for random reachable PUMA 560 poses, seeded within 0.3 rad",
          "[robot][ik]") {
  // Targets from random joint vectors inside the limits. A local solver seeded 0.3 rad away can still end in a
  // local minimum where a joint limit or a singularity lies between seed and solution: allowed for 1 % of the cases,
  // each reported with its message; every converged case must meet the pose to 1e-9.
  const Robot puma = test::load_shipped_robot("puma560.yaml");
  std::mt19937 rng(17);
  int converged = 0, cases = 1000;
  for (int n = 0; n < cases; ++n) {
    const Eigen::VectorXd q = random_within_limits(puma, rng);
    const Eigen::Isometry3d pose = forward_kinematics(puma, q);
    const Eigen::VectorXd seed = q + test::random_vector(rng, 6, 0.3);
    const IkResult r = inverse_kinematics(puma, pose, seed);
    if (r.summary.termination != Termination::kSuccess) {
      WARN("not converged: q = " << q.transpose() << " seed = " << seed.transpose() << ": " << r.summary.message);
      continue;
    }
    const Eigen::Isometry3d reached = forward_kinematics(puma, r.q);
    INFO("q = " << q.transpose() << " seed = " << seed.transpose());
    CHECK((reached.translation() - pose.translation()).norm() < 1e-9);
    CHECK(rotation_error(reached, pose) < 1e-9);
    ++converged;
  }
  CHECK(converged >= 0.99 * cases);
}

TEST_CASE("IK, five-axis task: position and tool axis met to 1e-9, the rotation about the axis left near the seed's",
          "[robot][ik]") {
  const Robot puma = test::load_shipped_robot("puma560.yaml");
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> turn(-M_PI, M_PI);
  IkOptions o;
  o.axis_only = true;
  int converged = 0, near_seed = 0;
  for (int n = 0; n < 300; ++n) {
    const Eigen::VectorXd q = random_within_limits(puma, rng);
    Eigen::Isometry3d target = forward_kinematics(puma, q);
    // Any rotation about the tool axis is the same five-axis target.
    target.linear() = target.linear() * Eigen::AngleAxisd(turn(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::VectorXd seed = q + test::random_vector(rng, 6, 0.2);
    const IkResult r = inverse_kinematics(puma, target, seed, o);
    if (r.summary.termination != Termination::kSuccess) {
      WARN("not converged: " << r.summary.message);
      continue;
    }
    const Eigen::Isometry3d reached = forward_kinematics(puma, r.q);
    CHECK((reached.translation() - target.translation()).norm() < 1e-9);
    CHECK((reached.linear().col(2) - target.linear().col(2)).norm() < 1e-9);
    // The free rotation is spent near the seed (the steps are minimum-norm): almost always within 1 rad of it,
    // although the full-pose target was turned by up to pi about the axis.
    if ((r.q - seed).norm() < 1.0) ++near_seed;
    ++converged;
  }
  CHECK(converged >= 0.98 * 300);
  CHECK(near_seed >= 0.95 * converged);
}

TEST_CASE("IK: the two-link arm, position only, every reachable point from a seed near it", "[robot][ik]") {
  const Robot arm = test::load_shipped_robot("twolink.yaml");
  std::mt19937 rng(3);
  IkOptions o;
  o.position_only = true;
  for (int n = 0; n < 200; ++n) {
    const Eigen::VectorXd q = test::random_vector(rng, 2, 3.0);
    const Eigen::Vector3d p = forward_kinematics(arm, q).translation();
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.translation() = p;
    const IkResult r = inverse_kinematics(arm, target, q + test::random_vector(rng, 2, 0.3), o);
    if (r.summary.manipulability < 1e-4) continue;  // the arm stretched or folded
    INFO("q = " << q.transpose() << ": " << r.summary.message);
    REQUIRE(r.summary.termination == Termination::kSuccess);
    CHECK((forward_kinematics(arm, r.q).translation() - p).norm() < 1e-9);
  }
}

TEST_CASE("IK along a path, each seeded by the previous solution, stays on the seed's branch", "[robot][ik]") {
  const Robot puma = test::load_shipped_robot("puma560.yaml");
  const Eigen::VectorXd q0 = (Eigen::VectorXd(6) << 0.3, -0.6, 0.4, 0.5, 0.9, -0.4).finished();
  const Eigen::VectorXd q1 = (Eigen::VectorXd(6) << 1.2, 0.2, -0.3, -0.6, 1.4, 0.8).finished();
  Eigen::VectorXd previous = q0;
  double worst = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const Eigen::VectorXd truth = q0 + (q1 - q0) * (k / 200.0);
    const IkResult r = inverse_kinematics(puma, forward_kinematics(puma, truth), previous);
    REQUIRE(r.summary.termination == Termination::kSuccess);
    worst = std::max(worst, (r.q - truth).cwiseAbs().maxCoeff());
    previous = r.q;
  }
  CHECK(worst < 1e-8);
}

TEST_CASE("inverse Jacobian: the joint velocities reproduce the tool twist, damped and reported at a singularity",
          "[robot][ik]") {
  const Robot puma = test::load_shipped_robot("puma560.yaml");
  std::mt19937 rng(5);
  for (int n = 0; n < 100; ++n) {
    Eigen::VectorXd q = test::random_vector(rng, 6, 2.5);
    q[4] = 0.5 + std::abs(q[4]);  // away from the wrist singularity
    const Eigen::VectorXd twist = test::random_vector(rng, 6, 1.0);
    const JointVelocity v = inverse_jacobian(puma, q, twist);
    if (v.damped) continue;
    CHECK((geometric_jacobian(puma, q) * v.qd - twist).norm() < 1e-9 * std::max(1.0, v.qd.norm()));
  }
  Eigen::VectorXd wrist_singular = Eigen::VectorXd::Zero(6);
  wrist_singular[1] = -0.5;
  wrist_singular[2] = 0.4;  // q5 = 0: joints 4 and 6 aligned
  const JointVelocity v = inverse_jacobian(puma, wrist_singular, test::random_vector(rng, 6, 1.0));
  CHECK(v.damped);
  CHECK(v.smallest_singular_value < 1e-9);
  CHECK(v.qd.allFinite());
}

TEST_CASE("IK: an unreachable pose ends with how far it stayed, not an exception", "[robot][ik]") {
  const Robot puma = test::load_shipped_robot("puma560.yaml");
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(5.0, 0.0, 0.0);
  const IkResult r = inverse_kinematics(puma, far, Eigen::VectorXd::Zero(6));
  CHECK(r.summary.termination != Termination::kSuccess);
  CHECK(r.summary.position_error > 4.0);
  CHECK_THAT(r.summary.message, Contains("from the target"));
}

}  // namespace
}  // namespace trajan
