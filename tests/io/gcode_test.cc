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
      "p.nc");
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
  const std::vector<GcodePoint> p = parse_gcode("G1 X0 Y0 Z0 A90 F100\nG1 B-90 C45\n", "o.nc");
  REQUIRE(p.size() == 2);
  CHECK(p[0].oriented);
  CHECK(p[0].rotation().isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(), 1e-15));
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  CHECK(p[1].rotation().isApprox(expected, 1e-15));
}

TEST_CASE("G-code: unsupported or malformed words are errors naming the line and the word", "[io][gcode]") {
  const auto message = [](const std::string& text) {
    try {
      (void)parse_gcode(text, "bad.nc");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("G1 X1 F100\nG2 X2 Y2 I1 J0\n"), StartsWith("bad.nc:2:") && Contains("'G2'"));
  CHECK_THAT(message("G1 X1 F100 S1000\n"), StartsWith("bad.nc:1:") && Contains("'S1000'"));
  CHECK_THAT(message("M3\n"), Contains("'M3'"));
  CHECK_THAT(message("G1 X1\n"), StartsWith("bad.nc:1:") && Contains("without a feed rate"));
  CHECK_THAT(message("X1 Y2\n"), Contains("a move before any G0 or G1"));
  CHECK_THAT(message("G1 X1..2 F1\n"), Contains("'X1..2' has no valid number"));
  CHECK_THAT(message("G1 X1 F-5\n"), Contains("must be positive"));
  CHECK_THAT(message("G1 X1 F5 (open comment\n"), Contains("not closed"));
  CHECK_THAT(message("G1.5 X1 F5\n"), Contains("must be an integer"));
  CHECK_THAT(message("(nothing)\n%\n"), Contains("has no move"));
  CHECK_THAT(message("G0 X1 #\n"), Contains("does not start with a word letter"));
}

}  // namespace
}  // namespace trajan::io
