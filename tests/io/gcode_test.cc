#include "trajan/io/gcode.h"

#include <catch2/catch.hpp>

#include "trajan/core/error.h"

namespace trajan::io {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using Catch::Matchers::WithinAbs;

void check_position(const GcodePoint& p, double x, double y, double z) {
  INFO("line " << p.line);
  CHECK_THAT(p.position.x(), WithinAbs(x, 1e-15));
  CHECK_THAT(p.position.y(), WithinAbs(y, 1e-15));
  CHECK_THAT(p.position.z(), WithinAbs(z, 1e-15));
}

TEST_CASE("G-code: absolute and incremental, mm and inch, modal motion and feed, comments and line numbers",
          "[io][gcode]") {
  const std::vector<GcodePoint> p = parse_gcode(
      "%\n"
      "(program header)\n"
      "N10 G21 G90 G17 G94\n"
      "N20 G0 X100 Y50 Z10 ; rapid to the start\n"
      "N30 G1 X120 F600\n"
      "N40 G91 Y-20 (incremental)\n"
      "N50 G20 X1 F10\n"
      "N60 G90 G21 x0y0z0\n"
      "G0 Z5\n"
      "M30\n"
      "G1 X999 (after the end: not read)\n",
      "p.nc").points;
  REQUIRE(p.size() == 6);
  check_position(p[0], 0.100, 0.050, 0.010);
  CHECK(p[0].rapid);
  CHECK(std::isinf(p[0].feed));
  check_position(p[1], 0.120, 0.050, 0.010);
  CHECK_FALSE(p[1].rapid);
  CHECK_THAT(p[1].feed, WithinAbs(0.6 / 60.0, 1e-15));  // 600 mm/min
  check_position(p[2], 0.120, 0.030, 0.010);           // G91: by -20 mm in y, the rest kept
  CHECK_THAT(p[2].feed, WithinAbs(0.6 / 60.0, 1e-15));   // F is modal
  check_position(p[3], 0.120 + 0.0254, 0.030, 0.010);  // G20: 1 inch, still incremental
  CHECK_THAT(p[3].feed, WithinAbs(10 * 0.0254 / 60.0, 1e-15));  // 10 in/min
  check_position(p[4], 0.0, 0.0, 0.0);                 // lower-case words, no spaces
  check_position(p[5], 0.0, 0.0, 0.005);
  CHECK(p[5].rapid);
  CHECK(p[2].line == 6);
  CHECK_FALSE(p[5].oriented);
}

TEST_CASE("G-code: A B C orientation in degrees, R = Rz(C) Ry(B) Rx(A)", "[io][gcode]") {
  const std::vector<GcodePoint> p = parse_gcode("G1 X0 Y0 Z0 A90 F100\nG1 B-90 C45\n", "o.nc").points;
  REQUIRE(p.size() == 2);
  CHECK(p[0].oriented);
  CHECK(p[0].rotation().isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(), 1e-15));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  CHECK(p[1].rotation().isApprox(expected, 1e-15));
}

std::string message(const std::string& text, const GcodeSettings& settings = {}) {
  try {
    (void)parse_gcode(text, "bad.nc", settings);
  } catch (const InvalidInput& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST_CASE("G-code: unsupported or malformed words are errors naming the line and the word", "[io][gcode]") {
  CHECK_THAT(message("G1 X1 F100\nG41 X2\n"), StartsWith("bad.nc:2:") && Contains("'G41'") && Contains("cannot be honoured"));
  CHECK_THAT(message("G93 G1 X1 F2\n"), Contains("'G93'") && Contains("inverse-time"));
  CHECK_THAT(message("G0 X0 Z5\nG1 X1 Q1 F50\n"), StartsWith("bad.nc:2:") && Contains("'Q1'") && Contains("G83"));
  CHECK_THAT(message("G0 X0\nG83 X1 Y1 Z-3 R1 F50\n"), StartsWith("bad.nc:2:") && Contains("'G83' is not supported"));
  CHECK_THAT(message("G28\n"), Contains("'G28' is not supported"));
  CHECK_THAT(message("M98 P1\n"), Contains("'M98' is not supported"));
  CHECK_THAT(message("G1 X1\n"), StartsWith("bad.nc:1:") && Contains("without a feed rate"));
  CHECK_THAT(message("X1 Y2\n"), Contains("a move before any G0, G1, G2, G3 or cycle"));
  CHECK_THAT(message("G1 X1..2 F1\n"), Contains("'X1..2' has no valid number"));
  CHECK_THAT(message("G1 X1 F-5\n"), Contains("must be positive"));
  CHECK_THAT(message("G1 X1 F5 (open comment\n"), Contains("not closed"));
  CHECK_THAT(message("G1.5 X1 F5\n"), Contains("'G1.5' is not supported"));
  CHECK_THAT(message("M3.5\n"), Contains("must be an integer"));
  CHECK_THAT(message("(nothing)\n%\n"), Contains("has no move"));
  CHECK_THAT(message("G0 X1 #\n"), Contains("does not start with a word letter"));
  CHECK_THAT(message("G0 X1 X2\n"), Contains("'X2' appears twice"));
  CHECK_THAT(message("G0 X1 I2\n"), Contains("'I2' is an arc centre offset"));
  CHECK_THAT(message("G0 X1 H1\n"), Contains("'H1' is read by G43 only"));
  CHECK_THAT(message("G4\n"), Contains("needs P"));
  CHECK_THAT(message("G0 X1\nG4 P1 X2\n"), Contains("put the dwell on its own line"));
  CHECK_THAT(message("G55 G0 X1\n"), Contains("'G55' is a work offset the problem does not give"));
  CHECK_THAT(message("G43 H3 G0 Z1\n"), Contains("'H3' has no tool length"));
  CHECK_THAT(message("G0 X0 Y0\nG2 X10 Y0 F100\n"), Contains("needs I J (the centre) or R in plane G17"));
  CHECK_THAT(message("G0 X0 Y0\nG2 X10 Y0 R4 F100\n"), Contains("shorter than half the chord"));
  CHECK_THAT(message("G91 G0 X0\nG81 X1 Y1 Z-1 R1 F10\n"), Contains("absolute mode (G90) only"));
}

TEST_CASE("G-code: a real mill program's non-moving words are kept as events at their line", "[io][gcode]") {
  GcodeSettings settings;
  settings.work_offsets[54] = Eigen::Vector3d(0.5, -0.1, 0.02);
  settings.tool_lengths[1] = 0.12;
  const GcodeProgram p = parse_gcode(
      "%\n"
      "O1000 (MILL)\n"
      "T1 M6\n"
      "G0 G90 G40 G21 G17 G94 G80\n"
      "G54 X-75 Y-75 S500 M3\n"
      "G43 Z100 H1\n"
      "G1 Z-1 F300 M8\n"
      "G4 P0.5\n"
      "X75\n"
      "G49 M9\n"
      "M5\n"
      "M30\n"
      "%\n",
      "mill.nc", settings);
  REQUIRE(p.points.size() == 4);
  check_position(p.points[0], 0.5 - 0.075, -0.1 - 0.075, 0.02);  // G54 applies to the first move already
  CHECK(p.points[0].tool_length == 0.0);
  check_position(p.points[1], 0.5 - 0.075, -0.1 - 0.075, 0.02 + 0.1);
  CHECK(p.points[1].tool_length == 0.12);
  CHECK(p.points[2].stop);
  CHECK(p.points[2].dwell == 0.5);
  CHECK_FALSE(p.points[3].stop);
  std::vector<std::string> events;
  for (const GcodeEvent& e : p.events) events.push_back(std::to_string(e.line) + ":" + e.what);
  const std::vector<std::string> expected{"2:program number O1000", "3:tool T1 selected", "3:tool change (M6) to T1",
                                          "5:spindle speed S500",   "5:spindle clockwise (M3)", "7:flood coolant on (M8)",
                                          "8:dwell P0.5 s (G4)",    "10:coolant off (M9)", "11:spindle stop (M5)",
                                          "12:M30 program end"};
  CHECK(events == expected);
  CHECK(p.events[6].points_before == 3);  // the dwell after the third point
}

TEST_CASE("G-code arcs: every point on the circle, every chord within the tolerance, planes G17 G18 G19, I J K and R",
          "[io][gcode]") {
  GcodeSettings settings;
  settings.arc_tolerance = 1e-5;
  struct Case {
    const char* program;
    int a, b;          // the plane's axes
    Eigen::Vector2d centre;
    double sweep;      // [rad], signed: counter-clockwise positive
  };
  const Case cases[] = {
      {"G21 G90 G17\nG0 X10 Y0 Z0\nG3 X0 Y10 I-10 J0 F600\n", 0, 1, {0.0, 0.0}, M_PI / 2},
      {"G21 G90 G17\nG0 X10 Y0 Z0\nG2 X0 Y10 I-10 J0 F600\n", 0, 1, {0.0, 0.0}, -3 * M_PI / 2},
      {"G21 G90 G17\nG0 X10 Y0 Z0\nG3 X10 Y0 I-10 J0 F600\n", 0, 1, {0.0, 0.0}, 2 * M_PI},  // full circle
      {"G21 G90 G17\nG0 X10 Y0 Z0\nG3 X0 Y10 R10 F600\n", 0, 1, {0.0, 0.0}, M_PI / 2},
      {"G21 G90 G17\nG0 X10 Y0 Z0\nG3 X0 Y-10 R-10 F600\n", 0, 1, {0.0, 0.0}, 3 * M_PI / 2},  // the long way
      {"G21 G90 G18\nG0 X0 Y0 Z10\nG3 X10 Z0 K-10 I0 F600\n", 2, 0, {0.0, 0.0}, M_PI / 2},  // ZX plane
      {"G21 G90 G19\nG0 X0 Y10 Z0\nG2 Y0 Z-10 J-10 K0 F600\n", 1, 2, {0.0, 0.0}, -M_PI / 2},  // YZ plane
      {"G20 G90 G17\nG0 X1 Y0 Z0\nG3 X-1 Y0 I-1 J0 F10\n", 0, 1, {0.0, 0.0}, M_PI},  // inch
  };
  for (const Case& c : cases) {
    INFO(c.program);
    const GcodeProgram p = parse_gcode(c.program, "arc.nc", settings);
    REQUIRE(p.points.size() > 2);
    const double unit = std::string(c.program).find("G20") != std::string::npos ? 0.0254 : 1e-3;
    const double radius = 10 * (unit == 0.0254 ? 0.1 : 1.0) * unit;
    double swept = 0.0, worst_chord = 0.0;
    for (std::size_t k = 0; k < p.points.size(); ++k) {
      const Eigen::Vector2d point(p.points[k].position[c.a], p.points[k].position[c.b]);
      CHECK((point - c.centre * unit).norm() == Approx(radius).epsilon(1e-9));
      if (k == 0) continue;
      const Eigen::Vector2d before(p.points[k - 1].position[c.a], p.points[k - 1].position[c.b]);
      const double angle = std::atan2(before.x() * point.y() - before.y() * point.x(), before.dot(point));
      swept += angle;
      worst_chord = std::max(worst_chord, radius * (1.0 - std::cos(angle / 2)));  // the chord's sagitta
      CHECK(p.points[k].feed > 0.0);
    }
    CHECK(swept == Approx(c.sweep).epsilon(1e-9));
    CHECK(worst_chord <= settings.arc_tolerance * (1 + 1e-9));
    CHECK(worst_chord > 0.5 * settings.arc_tolerance);  // no more points than the tolerance needs
  }
  // Helical: the third axis moves in proportion to the angle.
  const GcodeProgram helix = parse_gcode("G0 X10 Y0 Z0\nG3 X-10 Y0 Z-5 I-10 J0 F600\n", "helix.nc", settings);
  for (const GcodePoint& q : helix.points) {
    const double angle = std::atan2(q.position.y(), q.position.x());
    CHECK(q.position.z() == Approx(-0.005 * std::abs(angle) / M_PI).margin(1e-12));
  }
}

TEST_CASE("G-code drilling cycles G81 and G82 expand into their moves, G98 and G99 retraction", "[io][gcode]") {
  const GcodeProgram p = parse_gcode(
      "G21 G90 G17\nG0 X0 Y0 Z20\nG98 G81 X10 Y5 Z-3 R2 F60\nX20\nG99 G82 X30 Z-4 R2 P0.25\nG80\nG0 Z30\n", "drill.nc");
  std::vector<std::array<double, 3>> expected{{0, 0, 20},  {10, 5, 20}, {10, 5, 2}, {10, 5, -3}, {10, 5, 20},
                                              {20, 5, 20}, {20, 5, 2},  {20, 5, -3}, {20, 5, 20}, {30, 5, 20},
                                              {30, 5, 2},  {30, 5, -4}, {30, 5, 2},  {30, 5, 30}};
  REQUIRE(p.points.size() == expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    check_position(p.points[k], 1e-3 * expected[k][0], 1e-3 * expected[k][1], 1e-3 * expected[k][2]);
  }
  CHECK_FALSE(p.points[3].rapid);   // the feed down
  CHECK(p.points[4].rapid);         // the retraction
  CHECK(p.points[11].stop);         // G82 dwells at the bottom
  CHECK(p.points[11].dwell == 0.25);
}

}  // namespace
}  // namespace trajan::io
