#include "trajan/io/pose_generation.h"

#include <algorithm>
#include <stdexcept>

#include "trajan/core/error.h"
#include "trajan/lie/frenet_frame.h"
#include "trajan/lie/se3_screw.h"
#include "trajan/lie/tool_axis.h"

namespace trajan::io {
namespace {

void verify(const PoseSamples& s, const PoseProblem& problem) {
  const auto bug = [&](const std::string& what) {
    throw std::logic_error("profile " + problem.profile + " produced samples that " + what + " (a bug in trajan)");
  };
  if (!s.position.allFinite() || !s.quaternion.allFinite() || !s.body_velocity.allFinite() ||
      !s.body_acceleration.allFinite()) {
    bug("are not finite");
  }
  if (((s.quaternion.rowwise().norm().array() - 1.0).abs() > 1e-9).any()) bug("have quaternions that are not unit");
  const Eigen::Index last = s.t.size() - 1;
  if ((s.position.row(0).transpose() - problem.positions.front()).norm() > 1e-9 ||
      (s.position.row(last).transpose() - problem.positions.back()).norm() > 1e-9) {
    bug("miss the first or last position");
  }
}

}  // namespace

GeneratedPoses generate_poses(const PoseProblem& problem) {
  check_pose_profile(problem.profile, "profile ");
  GeneratedPoses g;
  const bool frenet = problem.profile == "frenet", tool_axis = problem.profile == "tool-axis";
  std::vector<Eigen::Matrix3d> rotations = problem.rotations;
  if (tool_axis) {
    rotations = tool_axis_frames(problem.axes, problem.rotations.empty() ? std::nullopt
                                                                         : std::optional(problem.rotations.front()));
    g.orientation = std::string("the tool axis through every pose's, the rotation about it free (parallel transport ") +
                    (problem.rotations.empty() ? "from a stated first frame" : "from the first pose's frame") + ")";
  } else if (frenet) {
    rotations.assign(problem.times.size(), Eigen::Matrix3d::Identity());  // not used: the frame rides on the path
    g.orientation = "the Frenet frame of the path (the poses' quaternions are not used)";
  } else if (problem.first_pose_without_quaternion >= 0) {
    throw InvalidInput("poses[" + std::to_string(problem.first_pose_without_quaternion) +
                       "] gives only a tool axis; profile " + problem.profile +
                       " needs a quaternion at every pose (tool-axis takes axes)");
  }
  if (problem.profile == "se3-screw") {
    const ScrewTrajectory screw = ScrewTrajectory::cubic_through(problem.times, problem.positions, rotations);
    g.samples = screw.sample(problem.sample_rate);
    double speed = 0.0;
    for (Eigen::Index n = 0; n < g.samples.t.size(); ++n) {
      speed = std::max(speed, screw.linear_velocity(g.samples.t[n]).norm());
    }
    g.sampled_peak_speed = speed;
  } else {
    const Se3Trajectory trajectory = Se3Trajectory::through_poses(
        problem.times, problem.positions, rotations,
        problem.profile == "se3-cubic" ? PositionInterpolation::kCubic : PositionInterpolation::kQuintic);
    g.samples =
        frenet ? frenet_samples(trajectory.position, problem.sample_rate) : trajectory.sample(problem.sample_rate);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
    g.position_summary = summarise(trajectory.position, JointLimits::unlimited(3), zero, zero);
  }
  verify(g.samples, problem);
  return g;
}

}  // namespace trajan::io
