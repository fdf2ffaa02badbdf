#include <catch2/catch.hpp>

#include "trajan/core/error.h"
#include "trajan/io/comparison_page.h"
#include "trajan/io/comparison_report.h"
#include "trajan/io/manifest.h"
#include "trajan/profiles/quintic.h"

namespace trajan::io {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

TEST_CASE("manifest: paths relative to the manifest, subcommand and options, comments and blank lines skipped",
          "[io][batch]") {
  const std::vector<BatchEntry> e = parse_manifest(
      "a.yaml\n\n# comment\n  sub/b.yaml optimize --objective min-jerk --duration 3  # tail comment\n/abs/c.yaml "
      "generate\n",
      "m.txt", "/data/batch");
  REQUIRE(e.size() == 3);
  CHECK(e[0].problem == "/data/batch/a.yaml");
  CHECK(e[0].command == "generate");
  CHECK(e[0].line == 1);
  CHECK(e[1].problem == "/data/batch/sub/b.yaml");
  CHECK(e[1].command == "optimise");
  CHECK(e[1].options == std::vector<std::string>{"--objective", "min-jerk", "--duration", "3"});
  CHECK(e[1].line == 4);
  CHECK(e[2].problem == "/abs/c.yaml");
}

TEST_CASE("manifest: bad lines are refused with the manifest and line named", "[io][batch]") {
  const auto message = [](const std::string& text) {
    try {
      (void)parse_manifest(text, "m.txt", ".");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("a.yaml\nb.yaml simulate\n"), StartsWith("m.txt:2:") && Contains("'simulate'"));
  CHECK_THAT(message("a.yaml generate --summary s.csv\n"), StartsWith("m.txt:1:") && Contains("--summary"));
  CHECK_THAT(message("# nothing\n\n"), Contains("lists no problem"));
}

TEST_CASE("comparison report: one row per profile, empty figures and a quoted reason where skipped", "[io][report]") {
  JointLimits limits{Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 4), Eigen::Vector2d(10, 20)};
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  const PiecewisePolynomial t = quintic(zero, Eigen::Vector2d(1, -1), zero, zero, zero, zero, 2.0);
  const TrajectorySummary s = summarise(t, limits, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
  const std::vector<ComparisonRow> rows{{"quintic", "ok", "", s, std::nullopt, std::nullopt},
                                        {"lfpb", "skipped", "needs times, \"t\"", std::nullopt, std::nullopt,
                                         std::nullopt}};
  const std::string csv = comparison_csv(rows, limits, false, false);
  const std::string header = csv.substr(0, csv.find('\n'));
  CHECK_THAT(header, StartsWith("profile,status,duration,peak_v1,peak_a1,peak_j1,ratio_v1,ratio_a1,ratio_j1,peak_v2"));
  CHECK_THAT(header, Contains(",max_violation,jerk_integral1,jerk_normalised1,rms_a1,jerk_integral2"));
  CHECK_THAT(csv, Contains("\nquintic,ok,2,"));
  const std::size_t columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  CHECK_THAT(csv, Contains("\nlfpb,skipped," + std::string(columns - 3, ',') + "\"needs times, \"\"t\"\"\"\n"));
  // RMS acceleration of the 10-15-6 quintic: sqrt(integral (h/T^2 60(s - 3s^2 + 2s^3))^2 ds) = h/T^2 sqrt(120/7).
  CHECK_THAT(s.rms_acceleration[0], Catch::Matchers::WithinRel(0.25 * std::sqrt(120.0 / 7.0), 1e-12));
}

TEST_CASE("comparison page: rounded values with units, ratios as percentages, over-limit cells marked, a duration "
          "chart", "[io][report]") {
  CHECK(rounded(1.6186104742632568) == "1.619");
  CHECK(rounded(114.86112) == "114.9");
  CHECK(rounded(3000.0) == "3000");
  CHECK(rounded(-0.0123456) == "-0.01235");
  CHECK(rounded(12345678.0) == "1.235e+07");
  CHECK(rounded(0.000123456) == "1.235e-04");
  CHECK(rounded(0.0) == "0");
  CHECK(rounded(INFINITY) == "inf");

  // Joint 2 of the second profile is 50 % over its velocity limit; the third profile was skipped.
  JointLimits limits{Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 4), Eigen::Vector2d(10, INFINITY)};
  TrajectorySummary ok, over;
  ok.duration = 1.6186104742632568;
  ok.peak_velocity = Eigen::Vector2d(0.5, 2.0), ok.peak_acceleration = Eigen::Vector2d(3, 1);
  ok.peak_jerk = Eigen::Vector2d(10, 5), ok.rms_acceleration = Eigen::Vector2d(1, 1);
  ok.jerk_integral = Eigen::Vector2d(1, 1);
  over = ok;
  over.duration = 0.80930523713162842;
  over.peak_velocity[1] = 3.0;
  over.peak_jerk[0] = INFINITY;
  for (TrajectorySummary* s : {&ok, &over}) set_limit_ratios(*s, limits);
  const std::vector<ComparisonRow> rows{{"quintic", "ok", "", ok, std::nullopt, std::nullopt},
                                        {"fast", "ok", "", over, std::nullopt, std::nullopt},
                                        {"lfpb", "skipped", "needs times, \"t\"", std::nullopt, std::nullopt,
                                         std::nullopt}};
  const std::string html = comparison_html("t", rows, limits, "deg", false, false, {"velocity.svg"});
  CHECK_THAT(html, Contains("<img src=\"velocity.svg\"") && Contains("needs times, &quot;t&quot;"));
  CHECK_THAT(html, Contains("<td>1.619</td>") && Contains("<td>0.8093</td>"));
  CHECK_THAT(html, Contains("<td>100.0 % (joint 2)</td>"));                 // quintic's worst velocity: at the limit
  CHECK_THAT(html, Contains("<td class=\"over\">150.0 % (joint 2)</td>"));  // fast's: over it
  CHECK_THAT(html, Contains("<td class=\"over\">171.9 (150.0 %)</td>"));    // 3 rad/s in deg/s, per joint
  CHECK_THAT(html, Contains("<td class=\"over\">impulse</td>"));            // an acceleration step against a limit
  CHECK_THAT(html, Contains("<td class=\"over\">impulse (joint 1)</td>"));
  CHECK_THAT(html, Contains("(no limit)") && Contains("[deg/s]"));
  CHECK(html.find("1.6186104742632568") == std::string::npos);            // full precision stays in report.csv
  // The chart: a bar per profile with figures, the one over a limit in red, the skipped one named.
  std::size_t bars = 0;
  for (std::size_t at = html.find("<rect"); at != std::string::npos; at = html.find("<rect", at + 1)) ++bars;
  CHECK(bars == 2);
  CHECK_THAT(html, Contains("fill=\"#c33\"") && Contains(">skipped</text>") && Contains(">1.619 s</text>"));
}

}  // namespace
}  // namespace trajan::io
