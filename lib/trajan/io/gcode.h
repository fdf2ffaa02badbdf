#pragma once

// G-code (issues 7 and 21), read as task-space via points. The dialect is RS-274/NGC as LinuxCNC documents it, the
// part that CAM post-processors for mills emit:
//   moves: G0 / G1 (modal) with X Y Z [length] and A B C [deg] (R = Rz(C) Ry(B) Rx(A)); G2 / G3 arcs (clockwise /
//     counter-clockwise seen from the plane normal's positive end) with centre offsets I J K (relative to the start)
//     or a radius R (negative: the arc longer than half a turn), in the plane G17 (XY, I J), G18 (ZX, K I) or G19
//     (YZ, J K), helical when the third axis moves; each arc becomes points whose chords stay within
//     GcodeSettings::arc_tolerance of the circle; canned drilling cycles G81 (drill) and G82 (drill, dwell P at the
//     bottom) expanded into their moves, with R, Z, G98 / G99 retraction (absolute distance mode only);
//   modes: F feed [length/min], G90 / G91 absolute / incremental, G20 / G21 inch / mm (mm by default), G94 feed per
//     minute, G54-G59 work offsets (from GcodeSettings, an error naming one that is not given), G43 H tool length
//     offset (GcodeSettings::tool_lengths; the programmed point is the tool tip, the robot's tool frame the spindle
//     nose: the nose goes the tool length back along the tool frame's z axis) and G49 cancelling it, and the modal
//     resets G40 G49 G80 G17 G94;
//   stops: G4 P dwell [s] and M0 / M1 program stops become a stop at the last point (a dwell of P, or 0 s);
//   events that do not move the tool are kept with their line (GcodeEvent): the program number O, tool T and tool
//     change M6, spindle S and M3 / M4 / M5, coolant M7 / M8 / M9, program end M2 / M30 (nothing after it is read);
//   N line numbers, comments in ( ) or after ;, % tape marks.
// Refused with the line and the word, since the path would not be the one the CAM tool meant: cutter radius
// compensation G41 / G42, inverse-time and per-revolution feed G93 / G95, peck drilling G83 and the other cycles,
// G28 / G30 homing, and any other word.

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace trajan::io {

struct GcodePoint {
  int line = 0;                                       // in the program, 1-based
  bool rapid = false;                                 // G0: no feed rate (the joint limits alone)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] the tool tip, work offset applied
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();    // A, B, C [rad]
  bool oriented = false;                              // A, B or C was given at or before this point
  double feed = 0.0;                                  // [m/s] G1's F; +infinity for G0
  double tool_length = 0.0;                           // [m] G43's offset in force (0: none)
  double dwell = 0.0;                                 // [s] stop here this long (G4, M0, M1, G82)
  bool stop = false;                                  // the tool comes to rest here (a dwell, even of 0 s)
  // A point of an arc (G2 G3): the move that ends here is a chord of the circle about `arc_centre` [m] in the plane
  // whose normal is base axis `arc_normal_axis` (0 x, 1 y, 2 z); -1 for straight moves.
  int arc_normal_axis = -1;
  Eigen::Vector3d arc_centre = Eigen::Vector3d::Zero();
  double arc_radius = 0.0;
  Eigen::Matrix3d rotation() const;                   // Rz(C) Ry(B) Rx(A)
};

// A word that does not move the tool, at its line, after `points_before` points of the program.
struct GcodeEvent {
  int line = 0;
  std::size_t points_before = 0;
  std::string what;  // e.g. "tool change to T1", "spindle clockwise at S500"
};

struct GcodeProgram {
  std::vector<GcodePoint> points;
  std::vector<GcodeEvent> events;
};

struct GcodeSettings {
  std::map<int, Eigen::Vector3d> work_offsets;  // 54..59 -> offset of the work origin in the base frame [m]
  std::map<int, double> tool_lengths;           // H number -> tool length [m]
  double arc_tolerance = 1e-5;                  // [m] largest distance of an arc's chords from the circle
};

// The end points of every move, in order, and the events. Throws InvalidInput naming source, line and word.
GcodeProgram parse_gcode(const std::string& text, const std::string& source, const GcodeSettings& settings = {});
GcodeProgram load_gcode(const std::string& path, const GcodeSettings& settings = {});

}  // namespace trajan::io
