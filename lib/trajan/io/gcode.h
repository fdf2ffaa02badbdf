#pragma once

// G-code (issue 7): the subset CAM tools emit for robots and machines, read as task-space via points.
//   G0 / G1 linear moves (modal) with X Y Z [length] and A B C [deg] (rotations about x, y, z: R = Rz(C) Ry(B) Rx(A)),
//   F feed rate [length/min] (modal), G90 / G91 absolute / incremental, G20 / G21 inch / mm (mm by default),
//   G17 and G94 (XY plane, feed per minute: what the subset assumes anyway), N line numbers, comments in ( ) or after
//   ;, % tape marks, M2 / M30 program end.
// Anything else (arcs G2/G3, tool changes, spindle words, ...) is an error naming the line and the word: never
// silently skipped, since the path would then not be the one the CAM tool meant.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace trajan::io {

struct GcodePoint {
  int line = 0;                                       // in the program, 1-based
  bool rapid = false;                                 // G0: no feed rate (the joint limits alone)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();    // A, B, C [rad]
  bool oriented = false;                              // A, B or C was given at or before this point
  double feed = 0.0;                                  // [m/s] G1's F; +infinity for G0
  Eigen::Matrix3d rotation() const;                   // Rz(C) Ry(B) Rx(A)
};

// The end points of every move, in order. Throws InvalidInput naming source, line and word.
std::vector<GcodePoint> parse_gcode(const std::string& text, const std::string& source);
std::vector<GcodePoint> load_gcode(const std::string& path);

}  // namespace trajan::io
