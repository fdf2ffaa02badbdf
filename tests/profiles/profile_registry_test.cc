#include "trajan/profiles/profile_registry.h"

#include <catch2/catch.hpp>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"
#include "trajan/core/trajectory_summary.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

namespace {

Problem three_joint_problem() {
  Problem p;
  p.limits = {Eigen::Vector3d(1.0, 1.2, 0.8), Eigen::Vector3d(2.0, 2.0, 3.0), Eigen::Vector3d(10.0, 8.0, 12.0)};
  p.waypoints = {{Eigen::Vector3d(0.0, 0.5, -0.2), {}, {}, {}},
                 {Eigen::Vector3d(1.0, 0.1, 0.3), {}, {}, {}},
                 {Eigen::Vector3d(0.4, -0.6, 0.6), {}, {}, {}}};
  return p;
}

}  // namespace

TEST_CASE("every profile generates through the waypoints", "[registry]") {
  for (const ProfileInfo& info : joint_profiles()) {
    Problem p = three_joint_problem();
    p.profile = info.name;
    const bool timed = info.name == "lfpb" || info.name == "linear-quintic";
    if (timed) {
      p.waypoints[1].t = 2.0;
      p.waypoints[2].t = 4.0;
    }
    if (info.name == "cubic-via-velocities") p.waypoints[1].qd = Eigen::Vector3d(0.1, -0.1, 0.2);
    if (info.name == "cubic-periodic") p.waypoints[2].q = p.waypoints[0].q;
    INFO(info.name);
    const PiecewisePolynomial traj = generate(p);
    CHECK(check_state(traj, traj.start_time(), 0, p.waypoints[0].q, 1e-12, "start") == "");
    CHECK(check_state(traj, traj.end_time(), 0, p.waypoints[2].q, 1e-10, "goal") == "");
    CHECK(check_continuity(traj, 1, 1e-9) == "");
    // Untimed profiles other than bang-bang are fitted to (or built within) the velocity and acceleration limits.
    if (info.name != "bang-bang" && !timed) CHECK(check_limits(traj, p.limits, 2, 1e-9) == "");
    if (info.name == "linear-quintic") CHECK(check_continuity(traj, 2, 1e-9) == "");  // 5-1-5: acceleration too
  }
}

TEST_CASE("time-fitted quintic touches its tightest limit", "[registry]") {
  Problem p = three_joint_problem();
  p.profile = "quintic";
  const TrajectorySummary s = summarise(generate(p), p.limits, p.start_acceleration(), p.goal_acceleration());
  const double worst = std::max({s.ratio_velocity.maxCoeff(), s.ratio_acceleration.maxCoeff(),
                                 s.ratio_jerk.maxCoeff()});
  CHECK_THAT(worst, WithinRel(1.0, 1e-12));
}

TEST_CASE("profiles refuse what they cannot honour", "[registry]") {
  Problem p = three_joint_problem();
  p.profile = "lfpb";
  CHECK_THROWS_WITH(generate(p), Contains("profile lfpb needs a time t on every waypoint"));
  p.profile = "cubic";
  p.waypoints[1].qd = Eigen::Vector3d::Zero();
  CHECK_THROWS_WITH(generate(p), Contains("waypoints[1].qd is given, but profile cubic chooses via-point qd itself"));
  p.profile = "no-such";
  CHECK_THROWS_WITH(generate(p), Contains("unknown profile 'no-such'; known profiles: bang-bang"));
  p = three_joint_problem();
  p.waypoints[0].qd = Eigen::Vector3d(0.1, 0, 0);
  p.profile = "double-s-stop";
  CHECK_THROWS_WITH(generate(p), Contains("double-s-stop with nonzero start or goal velocity"));
  p.profile = "double-s";  // through the via point, boundary velocities are fine
  CHECK_NOTHROW(generate(p));
  p = three_joint_problem();
  p.waypoints[1].t = 2.0;
  p.waypoints[2].t = 5.0;
  CHECK_THROWS_WITH(generate(p), Contains("profile double-s through via points chooses its own times"));
  p.profile = "double-s-stop";
  CHECK(generate(p).end_time() == 5.0);
  p = three_joint_problem();
  p.limits.jerk[1] = 0.0;
  CHECK_THROWS_WITH(generate(p), Contains("jerk limit 0 of joint 2 must be positive"));
  p = three_joint_problem();
  p.waypoints[1].t = 1.0;
  CHECK_THROWS_WITH(generate(p), Contains("waypoints[2] has no time t while waypoints[1] has one"));
}
