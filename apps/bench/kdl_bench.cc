// orocos KDL 1.5 beside trajan in the same run (issue 20), so that the README's ratios are measured side by side:
// inverse dynamics (KDL's recursive Newton-Euler), the joint-space mass matrix (ChainDynParam) and forward dynamics
// (ChainFdSolver_RNE), on the PUMA 560 and the Panda URDF. The KDL chain is built from trajan's robot model (per link
// a fixed segment for the frame before the joint, then the joint about its axis with the frame after it and the
// link's inertia), and each benchmark first checks that KDL's figures equal trajan's rigid-body ones (friction,
// armature and offsets are trajan's own terms, removed here): a mapping error would make the timings meaningless.

#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <map>
#include <random>

#include "trajan/dynamics/forward_dynamics.h"
#include "trajan/dynamics/inverse_dynamics.h"
#include "trajan/dynamics/mass_matrix.h"
#include "trajan/io/robot_file.h"

namespace {

using namespace trajan;

KDL::Frame to_kdl(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d& R = T.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(T.translation().x(), T.translation().y(), T.translation().z()));
}

KDL::Chain to_kdl(const Robot& robot) {
  KDL::Chain chain;
  for (const Link& l : robot.links) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(l.before)));
    const KDL::Vector axis(l.axis.x(), l.axis.y(), l.axis.z());
    const KDL::Joint joint(KDL::Vector::Zero(), axis,
                           l.type == JointType::kRevolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    const Eigen::Matrix3d& I = l.inertia;
    const KDL::RigidBodyInertia inertia(
        l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    chain.addSegment(KDL::Segment(joint, to_kdl(l.after), inertia));
  }
  return chain;
}

// The robot without the terms KDL does not model.
Robot rigid_body(Robot robot) {
  for (Link& l : robot.links) l.viscous = l.coulomb = l.armature = l.torque_offset = 0.0;
  return robot;
}

struct Case {
  Robot robot;
  RigidBodyModel model{Robot{}};  // trajan's precomputed chain, as KDL's solvers keep theirs
  KDL::Chain chain;
  KDL::Vector gravity;
  std::vector<Eigen::VectorXd> q, qd, qdd;
};

const Case& robot_case(const std::string& file) {
  static std::map<std::string, Case> cases;
  auto it = cases.find(file);
  if (it != cases.end()) return it->second;
  Case c;
  c.robot = rigid_body(io::load_robot(std::string(TRAJAN_SOURCE_DIR) + "/data/robots/" + file));
  c.model = RigidBodyModel(c.robot);
  c.chain = to_kdl(c.robot);
  c.gravity = KDL::Vector(c.robot.gravity.x(), c.robot.gravity.y(), c.robot.gravity.z());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const int n = c.robot.num_joints();
  for (int k = 0; k < 256; ++k) {
    Eigen::VectorXd a(n), b(n), d(n);
    for (int i = 0; i < n; ++i) a[i] = u(rng), b[i] = u(rng), d[i] = u(rng);
    c.q.push_back(a), c.qd.push_back(b), c.qdd.push_back(d);
  }
  return cases.emplace(file, std::move(c)).first->second;
}

// KDL's joint coordinate is trajan's q plus the joint's offset.
KDL::JntArray joints(const Robot& robot, const Eigen::VectorXd& x, bool position) {
  KDL::JntArray a(static_cast<unsigned>(x.size()));
  for (int i = 0; i < x.size(); ++i) a(i) = x[i] + (position ? robot.links[static_cast<std::size_t>(i)].offset : 0.0);
  return a;
}

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

void BM_Kdl_InverseDynamics(benchmark::State& state, const char* file) {
  const Case& c = robot_case(file);
  const unsigned n = static_cast<unsigned>(c.robot.num_joints());
  KDL::ChainIdSolver_RNE solver(c.chain, c.gravity);
  std::vector<KDL::JntArray> q, qd, qdd;
  for (std::size_t k = 0; k < 256; ++k) {
    q.push_back(joints(c.robot, c.q[k], true)), qd.push_back(joints(c.robot, c.qd[k], false));
    qdd.push_back(joints(c.robot, c.qdd[k], false));
  }
  const KDL::Wrenches none(c.chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(n);
  solver.CartToJnt(q[0], qd[0], qdd[0], none, tau);
  if (relative(tau.data, inverse_dynamics(c.robot, c.q[0], c.qd[0], c.qdd[0])) > 1e-9) {
    state.SkipWithError("KDL's torques differ from trajan's: the chain does not model the robot");
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    solver.CartToJnt(q[i], qd[i], qdd[i], none, tau);
    benchmark::DoNotOptimize(tau.data.data());
  }
}
BENCHMARK_CAPTURE(BM_Kdl_InverseDynamics, puma560, "puma560.yaml");
BENCHMARK_CAPTURE(BM_Kdl_InverseDynamics, panda, "panda.urdf");

void BM_Trajan_InverseDynamics(benchmark::State& state, const char* file) {
  const Case& c = robot_case(file);
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(inverse_dynamics(c.model, c.q[i], c.qd[i], c.qdd[i]));
  }
}
BENCHMARK_CAPTURE(BM_Trajan_InverseDynamics, puma560, "puma560.yaml");
BENCHMARK_CAPTURE(BM_Trajan_InverseDynamics, panda, "panda.urdf");

void BM_Kdl_MassMatrix(benchmark::State& state, const char* file) {
  const Case& c = robot_case(file);
  const unsigned n = static_cast<unsigned>(c.robot.num_joints());
  KDL::ChainDynParam solver(c.chain, c.gravity);
  std::vector<KDL::JntArray> q;
  for (std::size_t k = 0; k < 256; ++k) q.push_back(joints(c.robot, c.q[k], true));
  KDL::JntSpaceInertiaMatrix M(n);
  solver.JntToMass(q[0], M);
  if ((M.data - mass_matrix(c.robot, c.q[0])).norm() > 1e-9 * M.data.norm()) {
    state.SkipWithError("KDL's mass matrix differs from trajan's: the chain does not model the robot");
  }
  std::size_t k = 0;
  for (auto _ : state) {
    solver.JntToMass(q[k++ & 255], M);
    benchmark::DoNotOptimize(M.data.data());
  }
}
BENCHMARK_CAPTURE(BM_Kdl_MassMatrix, puma560, "puma560.yaml");
BENCHMARK_CAPTURE(BM_Kdl_MassMatrix, panda, "panda.urdf");

void BM_Trajan_MassMatrix(benchmark::State& state, const char* file) {
  const Case& c = robot_case(file);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mass_matrix(c.model, c.q[k++ & 255]));
}
BENCHMARK_CAPTURE(BM_Trajan_MassMatrix, puma560, "puma560.yaml");
BENCHMARK_CAPTURE(BM_Trajan_MassMatrix, panda, "panda.urdf");

void BM_Kdl_ForwardDynamics(benchmark::State& state, const char* file) {
  const Case& c = robot_case(file);
  const unsigned n = static_cast<unsigned>(c.robot.num_joints());
  KDL::ChainFdSolver_RNE solver(c.chain, c.gravity);
  std::vector<KDL::JntArray> q, qd, tau;
  for (std::size_t k = 0; k < 256; ++k) {
    q.push_back(joints(c.robot, c.q[k], true)), qd.push_back(joints(c.robot, c.qd[k], false));
    tau.push_back(joints(c.robot, inverse_dynamics(c.robot, c.q[k], c.qd[k], c.qdd[k]), false));
  }
  const KDL::Wrenches none(c.chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray qdd(n);
  solver.CartToJnt(q[0], qd[0], tau[0], none, qdd);
  if (relative(qdd.data, forward_dynamics(c.robot, c.q[0], c.qd[0], tau[0].data)) > 1e-8) {
    state.SkipWithError("KDL's accelerations differ from trajan's: the chain does not model the robot");
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    solver.CartToJnt(q[i], qd[i], tau[i], none, qdd);
    benchmark::DoNotOptimize(qdd.data.data());
  }
}
BENCHMARK_CAPTURE(BM_Kdl_ForwardDynamics, puma560, "puma560.yaml");
BENCHMARK_CAPTURE(BM_Kdl_ForwardDynamics, panda, "panda.urdf");

void BM_Trajan_ForwardDynamics(benchmark::State& state, const char* file) {
  const Case& c = robot_case(file);
  std::vector<Eigen::VectorXd> tau;
  for (std::size_t k = 0; k < 256; ++k) tau.push_back(inverse_dynamics(c.robot, c.q[k], c.qd[k], c.qdd[k]));
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ & 255;
    benchmark::DoNotOptimize(forward_dynamics(c.model, c.q[i], c.qd[i], tau[i]));
  }
}
BENCHMARK_CAPTURE(BM_Trajan_ForwardDynamics, puma560, "puma560.yaml");
BENCHMARK_CAPTURE(BM_Trajan_ForwardDynamics, panda, "panda.urdf");

}  // namespace
