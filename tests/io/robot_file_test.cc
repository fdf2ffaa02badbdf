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

TEST_CASE("URDF text that is not UTF-8 is refused before a parser reads it, the line and column named", "[robot-file][urdf]") {
  // A one-joint arm whose link name is U+00E4 U+2192 U+1F600 (2, 3 and 4 bytes of UTF-8): readable, and the writer keeps it.
  const std::string arm = "<?xml version='1.0' encoding='utf-8'?>\n<robot name='r'><link name='base'/>"
                          "<link name='a\xC3\xA4\xE2\x86\x92\xF0\x9F\x98\x80'><inertial><mass value='1'/>"
                          "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>"
                          "<joint name='j' type='revolute'><parent link='base'/><child link='a\xC3\xA4\xE2\x86\x92\xF0\x9F\x98\x80'/>"
                          "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  const Robot robot = io::parse_robot_urdf(arm, "arm.urdf");
  CHECK(io::parse_robot_urdf(io::robot_urdf(robot, arm, "arm.urdf"), "written.urdf").links.at(0).mass == 1.0);
  // TinyXML stepped past the end of the text over the fuzzer's sequences cut short: the first two cases.
  const std::string head = "<?xml version='1.0' encoding='utf-8'?>\n<robot name='r";
  CHECK_THROWS_WITH(io::parse_robot_urdf(head + "\xF0", "cut.urdf"),
                    Contains("cut.urdf: line 2, column 15: byte 0xF0 begins a UTF-8 sequence of 4 bytes that is cut short "
                             "by the end of the file: a URDF file must be UTF-8 text"));
  CHECK_THROWS_WITH(io::parse_robot_urdf(head + "\xE2\x86'/>", "cut.urdf"), Contains("line 2, column 15: byte 0xE2 begins a UTF-8 "
                                                                                      "sequence of 3 bytes that is broken"));
  CHECK_THROWS_WITH(io::parse_robot_urdf(head + "\xC3\xA4\xC0\xAF'/>", "overlong.urdf"),
                    Contains("overlong.urdf: line 2, column 16: byte 0xC0 begins no UTF-8 sequence"));
  CHECK_THROWS_WITH(io::parse_robot_urdf(head + "\xED\xA0\x80'/>", "surrogate.urdf"), Contains("byte 0xED begins a UTF-8 sequence of 3 "
                                                                                                "bytes that is broken"));
  CHECK_THROWS_WITH(io::parse_robot_urdf(head + std::string(1, '\0') + "'/>", "nul.urdf"),
                    Contains("nul.urdf: line 2, column 15: a NUL byte"));
  CHECK_THROWS_WITH(io::robot_urdf(robot, head + "\xF0", "cut.urdf"), Contains("cut.urdf: line 2, column 15: byte 0xF0"));
}

TEST_CASE("prismatic joints and modified DH load", "[robot-file]") {
  const Robot r = io::parse_robot_yaml(
      "convention: modified\njoints:\n  - {type: prismatic, alpha: 0.5, a: 0.1}\n  - {type: revolute, d: 0.2}\n", "m.yaml");
  CHECK(r.links[0].type == JointType::kPrismatic);
  CHECK(r.num_joints() == 2);
}
