#pragma once

// Robot files: the robot YAML of DESIGN.md (standard or modified DH) and URDF (through urdfdom), into one model.

#include <string>

#include "trajan/robot/robot_model.h"

namespace trajan::io {

// By extension: .urdf is URDF, anything else robot YAML. Throws InvalidInput naming the file, the joint and the
// rule broken (negative mass, inertia not positive semidefinite, unknown joint type, malformed XML, a chain that
// branches, ...).
Robot load_robot(const std::string& path);

Robot parse_robot_yaml(const std::string& text, const std::string& source);

// The robot as robot YAML (every number written so that it reads back exactly). Throws InvalidInput for a robot
// that did not come from DH parameters (a URDF robot): its kinematics has no robot-YAML form.
std::string robot_yaml(const Robot& robot);
Robot parse_robot_urdf(const std::string& xml, const std::string& source);

// The URDF the robot was read from (original_xml, from source), with the robot's inertial and joint parameters:
// each moving link's <inertial> (its fixed attachments' inertials are merged into it and removed, with a comment),
// <dynamics damping friction>, and trajan's <trajan:drive armature torque_offset> extension inside the joint.
// Everything else in the file is kept. Throws InvalidInput when the file's chain is not the robot's.
std::string robot_urdf(const Robot& robot, const std::string& original_xml, const std::string& source);

}  // namespace trajan::io
