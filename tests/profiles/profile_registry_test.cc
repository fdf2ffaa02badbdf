#include "trajan/profiles/profile_registry.h"

#include <catch2/catch.hpp>
#include <limits>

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

TEST_CASE("the self-check allows a velocity the acceleration times the rounding of long waypoint times",
          "[registry]") {
  // A random search over scales: LFPB through waypoint times up to 46,818 s under accelerations of 84 ended at
  // 1.1e-9 rad/s where 0 is the goal's, and the self-check called its own result a bug (its break times are known to
  // 16 eps of 46,818 s, its velocity to 84 times that).
  Problem p;
  p.limits = {Eigen::Vector3d(0.058344614722817136, 0.017387442164080894, 0.029390166259503692),
              Eigen::Vector3d(84.14972402708716, 69.375966537600974, 86.742662191839159),
              Eigen::Vector3d(0.025993043766451999, 0.022712711429943182, 0.01377134593654568)};
  const double q[6][3] = {{0, -83.366218832079923, -60.9423410885572},
                          {0, 29.356340377762013, 53.906909300464349},
                          {0, 80.206433448788104, 46.640229078957852},
                          {0, -22.386367328820402, 2.2135088734356194},
                          {0, 42.02048063053045, 72.850089555956018},
                          {0, 19.904135166235594, 60.476685831424746}};
  const double t[6] = {0, 14419.924008087681, 22591.274840013743, 37977.002979097648, 43575.645776491685,
                       46817.722948404364};
  for (int k = 0; k < 6; ++k) p.waypoints.push_back({Eigen::Vector3d(q[k][0], q[k][1], q[k][2]), {}, {}, t[k]});
  p.profile = "lfpb";
  const PiecewisePolynomial lfpb = generate(p);
  const Eigen::VectorXd end_velocity = lfpb.derivative_on_segment(lfpb.num_segments() - 1, lfpb.end_time(), 1);
  const double rounding = 16.0 * std::numeric_limits<double>::epsilon() * t[5] * 86.742662191839159;
  CHECK(end_velocity.cwiseAbs().maxCoeff() <= 1e-9 + rounding);
  CHECK(end_velocity.cwiseAbs().maxCoeff() > 1e-9);  // the case this is about: beyond the former 1e-9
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

TEST_CASE("double-s between two waypoints: any boundary states, joints synchronised; double-s-book is the book's",
          "[registry]") {
  Problem p = three_joint_problem();
  p.waypoints.erase(p.waypoints.begin() + 1);
  p.waypoints[0].qd = Eigen::Vector3d(0.5, -0.8, 0.0);
  p.waypoints[0].qdd = Eigen::Vector3d(1.0, 0.0, -2.0);
  p.waypoints[1].qd = Eigen::Vector3d(-0.3, 0.0, 0.4);
  p.waypoints[1].qdd = Eigen::Vector3d(0.0, 1.0, 0.0);
  p.profile = "double-s";
  const PiecewisePolynomial q = generate(p);
  const double T = q.end_time();
  for (int i = 0; i < 3; ++i) {
    CHECK_THAT(q.value(0.0)[i], Catch::Matchers::WithinAbs(p.waypoints[0].q[i], 1e-12));
    CHECK_THAT(q.derivative(0.0, 1)[i], Catch::Matchers::WithinAbs((*p.waypoints[0].qd)[i], 1e-12));
    CHECK_THAT(q.derivative(0.0, 2)[i], Catch::Matchers::WithinAbs((*p.waypoints[0].qdd)[i], 1e-12));
    CHECK_THAT(q.value(T)[i], Catch::Matchers::WithinAbs(p.waypoints[1].q[i], 1e-9));
    CHECK_THAT(q.derivative(T, 1)[i], Catch::Matchers::WithinAbs((*p.waypoints[1].qd)[i], 1e-9));
    CHECK_THAT(q.derivative(T, 2)[i], Catch::Matchers::WithinAbs((*p.waypoints[1].qdd)[i], 1e-9));
    CHECK(q.peak_abs(1)[i].value <= p.limits.velocity[i] * (1 + 1e-9));
    CHECK(q.peak_abs(2)[i].value <= p.limits.acceleration[i] * (1 + 1e-9));
    CHECK(q.peak_abs(3)[i].value <= p.limits.jerk[i] * (1 + 1e-9));
  }
  // With times: exactly that duration, or an error naming the waypoint when too short.
  p.waypoints[0].t = 1.0;
  p.waypoints[1].t = 1.0 + 2.0 * T;
  CHECK_THAT(generate(p).end_time(), Catch::Matchers::WithinAbs(1.0 + 2.0 * T, 1e-9));
  p.waypoints[1].t = 1.0 + 0.5 * T;
  CHECK_THROWS_WITH(generate(p), Contains("waypoints[1].t = "));
  // B&M Ex 3.11: the book's algorithm 1.9384 s, the time optimum 1.7804 s.
  Problem ex;
  ex.limits = {Eigen::VectorXd::Constant(1, 10.0), Eigen::VectorXd::Constant(1, 10.0),
               Eigen::VectorXd::Constant(1, 30.0)};
  ex.waypoints = {{Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 7.0), {}, {}},
                  {Eigen::VectorXd::Constant(1, 10.0), Eigen::VectorXd::Constant(1, 0.0), {}, {}}};
  ex.profile = "double-s-book";
  CHECK_THAT(generate(ex).end_time(), Catch::Matchers::WithinAbs(1.9384, 5e-5));
  ex.profile = "double-s";
  CHECK_THAT(generate(ex).end_time(), Catch::Matchers::WithinAbs(1.7804, 5e-5));
}
