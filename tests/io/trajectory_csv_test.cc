#include "trajan/io/trajectory_csv.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "trajan/core/error.h"
#include "trajan/io/summary_csv.h"
#include "trajan/profiles/quintic.h"

using Catch::Matchers::Contains;
using namespace trajan;

TEST_CASE("numbers are written shortest and read back exactly", "[csv]") {
  std::mt19937_64 rng(1401);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int trial = 0; trial < 1000; ++trial) {
    const double x = u(rng) * std::pow(10.0, static_cast<int>(trial % 40) - 20);
    const std::string text = io::format_number(x);
    CHECK(std::stod(text) == x);
  }
  CHECK(io::format_number(0.1) == "0.1");
  CHECK(io::format_number(INFINITY) == "inf");
}

TEST_CASE("trajectory CSV round-trips through the reader by column name", "[csv]") {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  const PiecewisePolynomial p = quintic(zero, Eigen::Vector2d(1.0, -2.0), zero, zero, zero, zero, 1.5);
  const TrajectorySamples s = p.sample(100.0);
  const io::CsvTable table = io::parse_csv(io::trajectory_csv(s), "traj.csv");
  CHECK(table.names == std::vector<std::string>{"t", "q1", "q2", "qd1", "qd2", "qdd1", "qdd2", "qddd1", "qddd2"});
  REQUIRE(table.column("t").size() == 151);
  for (int n = 0; n < 151; ++n) {
    CHECK(table.column("t")[n] == s.t[n]);
    CHECK(table.column("qd2")[n] == s.derivative[1](n, 1));
    CHECK(table.column("qddd1")[n] == s.derivative[3](n, 0));
  }
  CHECK_THROWS_WITH(table.column("q3"), Contains("traj.csv: no column 'q3'"));
}

TEST_CASE("CSV reader errors name the line and column", "[csv]") {
  CHECK_THROWS_WITH(io::parse_csv("t,q1\n0,1\n1,x\n", "log.csv"), Contains("log.csv:3: column 'q1': 'x' is not a number"));
  CHECK_THROWS_WITH(io::parse_csv("t,q1\n0,1,2\n", "log.csv"), Contains("log.csv:2: 3 cells; the header has 2"));
  CHECK_THROWS_WITH(io::parse_csv("t,t\n", "log.csv"), Contains("duplicate column 't'"));
  CHECK_THROWS_WITH(io::parse_csv("", "log.csv"), Contains("empty CSV"));
}

TEST_CASE("summary CSV has the DESIGN.md columns", "[csv]") {
  TrajectorySummary s;
  s.duration = 2.0;
  s.peak_velocity = s.peak_acceleration = s.peak_jerk = Eigen::Vector2d(1, 2);
  s.ratio_velocity = s.ratio_acceleration = s.ratio_jerk = Eigen::Vector2d(0.5, 1);
  s.jerk_integral = Eigen::Vector2d(3, INFINITY);
  const std::string csv = io::summary_csv({{"quintic", s}});
  CHECK(csv.rfind("profile,duration,peak_v1,peak_a1,peak_j1,ratio_v1,ratio_a1,ratio_j1,peak_v2,", 0) == 0);
  CHECK_THAT(csv, Contains(",max_violation,jerk_integral1,jerk_integral2\nquintic,2,1,1,1,0.5,0.5,0.5,2,2,2,1,1,1,0,3,inf\n"));
}
