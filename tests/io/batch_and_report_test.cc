#include <catch2/catch.hpp>

#include "trajan/core/error.h"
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
  const std::string html = comparison_html("t", rows, limits, false, false, {"velocity.svg"});
  CHECK_THAT(html, Contains("<img src=\"velocity.svg\"") && Contains("needs times, &quot;t&quot;"));
}

}  // namespace
}  // namespace trajan::io
