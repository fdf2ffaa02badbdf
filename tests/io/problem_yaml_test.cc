#include "trajan/io/problem_yaml.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "trajan/core/error.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace trajan;

TEST_CASE("problem YAML: the DESIGN.md example reads, degrees become radians", "[problem-yaml]") {
  const io::ProblemFile file = io::parse_problem(R"(
name: example
units: deg
limits:
  velocity: [100, 95, 100]
  acceleration: [60, 60, 75]
  jerk: [60, 66, 85]
waypoints:
  - q: [-10, 20, 15]
  - q: [55, 35, 30]
profile: double-s
sample_rate: 1000
)", "example.yaml");
  const Problem& p = std::get<Problem>(file);
  CHECK(p.name == "example");
  CHECK(p.units == "deg");
  CHECK(p.num_joints() == 3);
  CHECK_THAT(p.waypoints[1].q[0], WithinRel(55.0 * M_PI / 180.0, 1e-15));
  CHECK_THAT(p.limits.jerk[1], WithinRel(66.0 * M_PI / 180.0, 1e-15));
  CHECK_FALSE(p.has_times());
  CHECK(p.profile == "double-s");
}

TEST_CASE("problem YAML: one number serves every joint, missing limits are infinite", "[problem-yaml]") {
  const Problem p = std::get<Problem>(io::parse_problem(
      "limits: {velocity: 2}\nwaypoints: [{q: [0, 1], t: 0}, {q: [1, 1], t: 2, qd: [0, 0]}]\n", "s.yaml"));
  CHECK(p.limits.velocity == Eigen::Vector2d(2, 2));
  CHECK(std::isinf(p.limits.jerk[0]));
  CHECK(p.has_times());
  CHECK(p.times() == std::vector<double>{0.0, 2.0});
}

TEST_CASE("problem YAML: errors name file, line, field, joint and value", "[problem-yaml]") {
  CHECK_THROWS_WITH(io::parse_problem("limits:\n  jerk: [1, -3]\nwaypoints: [{q: [0, 0]}, {q: [1, 1]}]\n", "p.yaml"),
                    Contains("p.yaml:2:13: limits.jerk[1] (joint 2): -3: must be positive"));
  CHECK_THROWS_WITH(io::parse_problem("waypoints: [{q: [0]}, {q: [x]}]\n", "p.yaml"),
                    Contains("waypoints[1].q[0] (joint 1): 'x' is not a number"));
  CHECK_THROWS_WITH(io::parse_problem("waypoints: [{q: [0]}, {q: [1], qd: [1, 2]}]\n", "p.yaml"),
                    Contains("waypoints[1].qd: has 2 entries; expected 1"));
  CHECK_THROWS_WITH(io::parse_problem("units: grad\nwaypoints: [{q: [0]}, {q: [1]}]\n", "p.yaml"),
                    Contains("units: 'grad' is not rad or deg"));
  CHECK_THROWS_WITH(io::parse_problem("waypoints: [{q: [0], v: 1}, {q: [1]}]\n", "p.yaml"),
                    Contains("waypoints[0].v: unknown field (known: q, qd, qdd, t)"));
  CHECK_THROWS_WITH(io::parse_problem("[1, 2]\n", "p.yaml"), Contains("must be a YAML mapping"));
  CHECK_THROWS_WITH(io::parse_problem("a: [1\n", "p.yaml"), Contains("p.yaml:2:1: not valid YAML"));
}

TEST_CASE("pose problems read positions and unit quaternions", "[problem-yaml]") {
  const io::PoseProblem p = std::get<io::PoseProblem>(io::parse_problem(R"(
poses:
  - {t: 0, position: [0, 0, 0], quaternion: [1, 0, 0, 0]}
  - {t: 1, position: [1, 0, 0], quaternion: [0, 0, 0, 1]}
)", "pose.yaml"));
  CHECK(p.times == std::vector<double>{0.0, 1.0});
  CHECK((p.rotations[1] - Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()).norm() < 1e-15);
  CHECK_THROWS_WITH(io::parse_problem("poses: [{t: 0, position: [0, 0, 0], quaternion: [1, 1, 0, 0]},"
                                      " {t: 1, position: [0, 0, 0], quaternion: [1, 0, 0, 0]}]\n", "pose.yaml"),
                    Contains("poses[0].quaternion: must be a unit quaternion"));
}
