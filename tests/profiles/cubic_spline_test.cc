#include "trajan/profiles/cubic_spline.h"

#include <catch2/catch.hpp>
#include <random>

#include "support/trajectory_checks.h"
#include "trajan/core/error.h"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace trajan;
using namespace trajan::test;

namespace {

struct RandomWaypoints {
  std::vector<double> t;
  Eigen::MatrixXd q;
};

RandomWaypoints random_waypoints(std::mt19937& rng, int knots, int joints) {
  std::uniform_real_distribution<double> u(-3.0, 3.0), d(0.2, 3.0);
  RandomWaypoints w{{u(rng)}, Eigen::MatrixXd(knots, joints)};
  for (int k = 1; k < knots; ++k) w.t.push_back(w.t.back() + d(rng));
  for (int k = 0; k < knots; ++k) {
    for (int i = 0; i < joints; ++i) w.q(k, i) = u(rng);
  }
  return w;
}

std::string check_interpolates(const PiecewisePolynomial& p, const RandomWaypoints& w) {
  for (int k = 0; k < w.q.rows(); ++k) {
    const std::string e = check_state(p, w.t[k], 0, w.q.row(k).transpose(), 1e-10, "waypoint");
    if (!e.empty()) return e;
  }
  return {};
}

}  // namespace

TEST_CASE("approach 2: heuristic via velocities", "[cubic-spline]") {
  Eigen::MatrixXd q(4, 1);
  q << 0.0, 1.0, 3.0, 2.0;
  const auto v = heuristic_via_velocities({0, 1, 2, 4}, q, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  CHECK(v[1][0] == 1.5);  // slopes 1 and 2: same sign, mean
  CHECK(v[2][0] == 0.0);  // slopes 2 and -0.5: sign change
}

TEST_CASE("approach 3 solves the tridiagonal system of Biagiotti & Melchiorri (4.26)", "[cubic-spline]") {
  // Equal durations T, clamped ends at rest: T v_{k-1} + 4 T v_k + T v_{k+1} = 3 (q_{k+1} - q_{k-1}).
  Eigen::MatrixXd q(4, 1);
  q << 0.0, 1.0, 3.0, 2.0;
  const PiecewisePolynomial p = cubic_spline_continuous_acceleration({0, 1, 2, 3}, q, SplineEnds::kClamped,
                                                                     Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
  const double v1 = p.derivative(1.0, 1)[0], v2 = p.derivative(2.0, 1)[0];
  CHECK_THAT(4 * v1 + v2, WithinAbs(3.0 * (3.0 - 0.0), 1e-12));
  CHECK_THAT(v1 + 4 * v2, WithinAbs(3.0 * (2.0 - 1.0), 1e-12));
}

TEST_CASE("multipoint cubics on 1,000 random cases each", "[cubic-spline][random]") {
  std::mt19937 rng(909);
  for (int trial = 0; trial < 1000; ++trial) {
    const int knots = 2 + trial % 7, joints = 1 + trial % 3;
    RandomWaypoints w = random_waypoints(rng, knots, joints);
    const Eigen::VectorXd v0 = w.q.row(0).transpose() * 0.3, v1 = w.q.row(knots - 1).transpose() * -0.2;
    INFO("trial " << trial << ": times " << Eigen::Map<Eigen::VectorXd>(w.t.data(), knots).transpose()
                  << "\nq =\n" << w.q);

    Eigen::MatrixXd given = Eigen::MatrixXd::Random(knots, joints);
    const PiecewisePolynomial approach1 = cubic_spline_given_velocities(w.t, w.q, given);
    CHECK(check_interpolates(approach1, w) == "");
    for (int k = 0; k < knots; ++k) CHECK(check_state(approach1, w.t[k], 1, given.row(k).transpose(), 1e-10, "v") == "");
    CHECK(check_continuity(approach1, 1, 1e-10) == "");
    CHECK(check_derivatives_by_finite_differences(approach1) == "");

    const PiecewisePolynomial approach2 = cubic_spline_heuristic(w.t, w.q, v0, v1);
    CHECK(check_interpolates(approach2, w) == "");
    CHECK(check_state(approach2, w.t.front(), 1, v0, 1e-12, "v0") == "");
    CHECK(check_continuity(approach2, 1, 1e-10) == "");

    const PiecewisePolynomial clamped = cubic_spline_continuous_acceleration(w.t, w.q, SplineEnds::kClamped, v0, v1);
    CHECK(check_interpolates(clamped, w) == "");
    CHECK(check_state(clamped, w.t.front(), 1, v0, 1e-10, "v0") == "");
    CHECK(check_state(clamped, w.t.back(), 1, v1, 1e-10, "v1") == "");
    CHECK(check_continuity(clamped, 2, 1e-9) == "");
    CHECK(check_derivatives_by_finite_differences(clamped) == "");

    const PiecewisePolynomial natural = cubic_spline_continuous_acceleration(w.t, w.q, SplineEnds::kNatural, v0, v1);
    CHECK(check_interpolates(natural, w) == "");
    CHECK(check_state(natural, w.t.front(), 2, Eigen::VectorXd::Zero(joints), 1e-9, "a0") == "");
    CHECK(check_state(natural, w.t.back(), 2, Eigen::VectorXd::Zero(joints), 1e-9, "a1") == "");
    CHECK(check_continuity(natural, 2, 1e-9) == "");

    w.q.row(knots - 1) = w.q.row(0);
    const PiecewisePolynomial periodic = cubic_spline_continuous_acceleration(w.t, w.q, SplineEnds::kPeriodic, v0, v1);
    CHECK(check_interpolates(periodic, w) == "");
    CHECK(check_continuity(periodic, 2, 1e-9) == "");
    for (int order : {1, 2}) {
      CHECK(check_state(periodic, w.t.back(), order, periodic.derivative(w.t.front(), order), 1e-9, "wrap") == "");
    }
  }
}

TEST_CASE("a periodic spline must end where it starts", "[cubic-spline]") {
  Eigen::MatrixXd q(3, 1);
  q << 0.0, 1.0, 0.5;
  CHECK_THROWS_WITH(cubic_spline_continuous_acceleration({0, 1, 2}, q, SplineEnds::kPeriodic, Eigen::VectorXd::Zero(1),
                                                         Eigen::VectorXd::Zero(1)),
                    Contains("joint 1 starts at 0 and ends at 0.5"));
}
