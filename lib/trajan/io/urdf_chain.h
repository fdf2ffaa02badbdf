#pragma once

// The serial chain of a URDF model as trajan reads it (internal to io): the moving joints from the root, each with
// the fixed transforms before it and the links rigidly attached to its child by fixed joints (their mass belongs to
// the moving link). The reader and the writer walk it the same way.

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace trajan::io::detail {

// trajan's URDF extension: inside a <joint>, <trajan:drive armature="..." torque_offset="..."/> (URDF has no element
// for rotor inertia or a torque offset; other readers ignore it), with xmlns:trajan on <robot>.
inline constexpr const char* kDriveElement = "trajan:drive";
inline constexpr const char* kTrajanNamespace = "urn:trajan";

struct UrdfAttachedLink {
  urdf::LinkConstSharedPtr link;
  Eigen::Isometry3d placement;  // the attached link's frame in the moving link's frame
};

struct UrdfMovingJoint {
  urdf::JointConstSharedPtr joint;
  urdf::LinkConstSharedPtr child;
  Eigen::Isometry3d before;                // the previous moving link's frame to this joint's frame
  std::vector<UrdfAttachedLink> attached;  // fixed to the child, up to the next moving joint
};

struct UrdfChain {
  std::vector<UrdfMovingJoint> joints;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();  // the last fixed transforms, in the last link's frame
};

// urdfdom's model of the text. Throws InvalidInput naming the source, and the line and column, for text that is not
// UTF-8 (which TinyXML, urdfdom's parser, could read past the end of), and for a file urdfdom does not accept.
urdf::ModelInterfaceSharedPtr read_urdf_model(const std::string& xml, const std::string& source);

Eigen::Isometry3d to_isometry(const urdf::Pose& pose);

// Throws InvalidInput naming the source and the link or joint for a branching chain or a floating/planar joint.
UrdfChain serial_chain(const urdf::ModelInterface& model, const std::string& source);

}  // namespace trajan::io::detail
