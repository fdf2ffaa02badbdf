#include "ik_command.h"

#include <iomanip>
#include <iostream>

#include "exit_codes.h"
#include "trajan/core/error.h"
#include "trajan/io/atomic_file.h"
#include "trajan/io/robot_file.h"
#include "trajan/io/task_space.h"
#include "trajan/io/trajectory_csv.h"
#include "trajan/lie/so3.h"
#include "trajan/robot/inverse_kinematics.h"
#include "trajan/robot/kinematics.h"

namespace trajan::cli {
namespace {

struct IkOptionsCli {
  std::string robot, poses, output;
  std::vector<double> tool, seed;
  bool axis_only = false;
};

int run(const IkOptionsCli& o) {
  Robot robot = io::load_robot(o.robot);
  const int n = robot.num_joints();
  if (!o.tool.empty()) {
    if (o.tool.size() != 3) throw InvalidInput("--tool takes x,y,z [m]: the tool point in the last link's frame");
    robot.tool.translation() = Eigen::Vector3d(o.tool[0], o.tool[1], o.tool[2]);
  }
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(n);
  if (!o.seed.empty()) {
    if (static_cast<int>(o.seed.size()) != n) {
      throw InvalidInput("--seed has " + std::to_string(o.seed.size()) + " values; robot " + robot.name + " has " +
                         std::to_string(n) + " joints");
    }
    seed = Eigen::Map<const Eigen::VectorXd>(o.seed.data(), n);
  }
  const io::CsvTable table = io::load_csv(o.poses, "the pose CSV");
  const std::vector<double>& t = table.column("t");
  std::vector<Eigen::Isometry3d> poses;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < t.size(); ++k) {
    Eigen::Quaterniond quaternion(table.column("qw")[k], table.column("qx")[k], table.column("qy")[k],
                                  table.column("qz")[k]);
    if (!(quaternion.norm() > 1e-9)) {
      throw InvalidInput(o.poses + ": row " + std::to_string(k + 2) + " has a zero quaternion");
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = quaternion.normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(table.column("x")[k], table.column("y")[k], table.column("z")[k]);
    poses.push_back(pose);
    names.push_back(o.poses + ": row " + std::to_string(k + 2) + " (t = " + io::format_number(t[k]) + " s)");
  }
  const io::JointWaypoints joints = io::solve_poses(robot, poses, names, seed, o.axis_only);
  // Joint velocities by the inverse Jacobian of the tool twist: the linear velocity by central differences of the
  // positions (one-sided at the ends), the angular velocity from the CSV's body angular velocity where it has one
  // (omega_base = R omega_body), else by differences of the rotations.
  const bool has_omega = table.columns.count("wx") && table.columns.count("wy") && table.columns.count("wz");
  std::vector<Eigen::VectorXd> qd;
  int damped = 0;
  for (std::size_t k = 0; k < t.size() && t.size() > 1; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, t.size() - 1);
    const double dt = t[b] - t[a];
    Eigen::VectorXd twist(6);
    twist.head<3>() = (poses[b].translation() - poses[a].translation()) / dt;
    if (has_omega) {
      twist.tail<3>() = poses[k].linear() * Eigen::Vector3d(table.column("wx")[k], table.column("wy")[k], table.column("wz")[k]);
    } else {
      twist.tail<3>() = so3::log(poses[b].linear() * poses[a].linear().transpose()) / dt;
    }
    const JointVelocity v = inverse_jacobian(robot, joints.q[k], twist, n < 6);
    damped += v.damped ? 1 : 0;
    qd.push_back(v.qd);
  }
  if (!o.output.empty()) {
    std::string csv = "t";
    for (int i = 1; i <= n; ++i) csv += ",q" + std::to_string(i);
    for (int i = 1; i <= n && !qd.empty(); ++i) csv += ",qd" + std::to_string(i);
    csv += "\n";
    for (std::size_t k = 0; k < t.size(); ++k) {
      csv += io::format_number(t[k]);
      for (int i = 0; i < n; ++i) csv += "," + io::format_number(joints.q[k][i]);
      for (int i = 0; i < n && !qd.empty(); ++i) csv += "," + io::format_number(qd[k][i]);
      csv += "\n";
    }
    io::AtomicOutputs outputs;
    outputs.add(o.output, csv);
    outputs.commit();
  }
  std::cout << "robot " << robot.name << ", " << poses.size() << " poses, IK residuals per pose:\n"
            << std::setw(8) << "pose" << std::setw(12) << "t [s]" << std::setw(16) << "position [m]" << std::setw(16)
            << "rotation [rad]" << std::setw(12) << "iterations" << std::setw(16) << "manipulability\n";
  double worst_p = 0.0, worst_r = 0.0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const IkSummary& s = joints.ik[k];
    worst_p = std::max(worst_p, s.position_error);
    worst_r = std::max(worst_r, s.orientation_error);
    if (poses.size() > 40 && k >= 20 && k + 20 < poses.size()) continue;  // long paths: the first and last 20
    std::cout << std::setw(8) << k << std::setw(12) << t[k] << std::setw(16) << std::setprecision(3)
              << s.position_error << std::setw(16) << s.orientation_error << std::setw(12) << s.iterations
              << std::setw(15) << std::setprecision(4) << s.manipulability << "\n";
  }
  std::cout << "worst residual " << std::setprecision(3) << worst_p << " m, " << worst_r << " rad\n";
  if (damped > 0) {
    std::cout << "near a singularity at " << damped << " poses: their joint velocities come from the damped inverse "
              << "Jacobian and miss the twist there\n";
  }
  return kSuccess;
}

}  // namespace

void add_ik_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<IkOptionsCli>();
  CLI::App* cmd = app.add_subcommand("ik", "Inverse kinematics of each pose of an orientation CSV (t,x,y,z,qw,qx,qy,qz)");
  cmd->add_option("robot", o->robot, "Robot file (YAML or .urdf)")->required();
  cmd->add_option("poses", o->poses, "Pose CSV: t,x,y,z,qw,qx,qy,qz (other columns ignored)")->required();
  cmd->add_option("-o,--output", o->output, "Joint CSV to write: t,q1..qn");
  cmd->add_option("--tool", o->tool, "Tool point x,y,z [m] in the last link's frame (default: its origin)")->delimiter(',');
  cmd->add_option("--seed", o->seed, "Joint angles [rad] the first pose is solved from (default 0)")->delimiter(',');
  cmd->add_flag("--axis-only", o->axis_only,
                "Five-axis task: meet the position and the tool's z axis only; the rotation about it is free");
  cmd->callback([o, &exit_code] { exit_code = run_reporting_errors([&] { return run(*o); }); });
}

}  // namespace trajan::cli
