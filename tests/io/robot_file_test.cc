#include "trajan/io/robot_file.h"

#include <catch2/catch.hpp>

#include "trajan/core/error.h"

using Catch::Matchers::Contains;
using namespace trajan;

TEST_CASE("robot YAML errors name the file, joint and rule", "[robot-file]") {
  const std::string head = "name: r\njoints:\n";
  CHECK_THROWS_WITH(io::parse_robot_yaml(head + "  - {mass: -1}\n", "r.yaml"),
                    Contains("r.yaml: joints[0] (link 1): mass -1 must be zero or positive"));
  CHECK_THROWS_WITH(io::parse_robot_yaml(head + "  - {mass: 1, inertia: [1, -1, 1, 0, 0, 0]}\n", "r.yaml"),
                    Contains("inertia about the COM is not positive semidefinite"));
  CHECK_THROWS_WITH(io::parse_robot_yaml(head + "  - {mass: 1, inertia: [1, 1, 1, 2, 0, 0]}\n", "r.yaml"),
                    Contains("not positive semidefinite (smallest eigenvalue -1)"));
  CHECK_THROWS_WITH(io::parse_robot_yaml(head + "  - {type: spherical}\n", "r.yaml"),
                    Contains("joints[0].type: 'spherical' is not revolute or prismatic"));
  CHECK_THROWS_WITH(io::parse_robot_yaml(head + "  - {mas: 1}\n", "r.yaml"), Contains("joints[0].mas: unknown field"));
  CHECK_THROWS_WITH(io::parse_robot_yaml("joints: []\n", "r.yaml"), Contains("joints: must be a non-empty list"));
}

TEST_CASE("URDF errors: malformed XML and branching chains", "[robot-file][urdf]") {
  CHECK_THROWS_WITH(io::parse_robot_urdf("<robot name='x'><link name='a'>", "bad.urdf"), Contains("bad.urdf: not a valid URDF"));
  const std::string branching = R"(<robot name="y"><link name="base"/><link name="a"/><link name="b"/>
    <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><limit effort="1" velocity="1"/></joint>
    <joint name="j2" type="revolute"><parent link="base"/><child link="b"/><limit effort="1" velocity="1"/></joint>
    </robot>)";
  CHECK_THROWS_WITH(io::parse_robot_urdf(branching, "branch.urdf"), Contains("has 2 child joints"));
}

TEST_CASE("prismatic joints and modified DH load", "[robot-file]") {
  const Robot r = io::parse_robot_yaml(
      "convention: modified\njoints:\n  - {type: prismatic, alpha: 0.5, a: 0.1}\n  - {type: revolute, d: 0.2}\n", "m.yaml");
  CHECK(r.links[0].type == JointType::kPrismatic);
  CHECK(r.num_joints() == 2);
}
