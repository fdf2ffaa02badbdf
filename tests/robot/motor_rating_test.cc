#include "trajan/robot/motor_rating.h"

#include <catch2/catch.hpp>

#include "trajan/core/error.h"
#include "trajan/io/robot_file.h"

namespace trajan {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

TEST_CASE("motor ratings to joint limits: speed / N, acceleration / N, torque x N", "[robot][motor]") {
  MotorRating m;
  m.rated_speed_rpm = 3000;  // SGMAH (the notes' table)
  m.max_speed_rpm = 5000;
  m.rated_acceleration = 57500;
  m.rated_torque = 1.27;
  m.peak_torque = 3.82;
  m.gear_ratio = 100;
  const JointRatings j = joint_ratings(m);
  CHECK_THAT(j.velocity, WithinRel(3000 * 2 * M_PI / 60 / 100, 1e-15));  // 3.1416 rad/s
  CHECK_THAT(j.max_velocity, WithinRel(5000 * 2 * M_PI / 60 / 100, 1e-15));
  CHECK_THAT(j.acceleration, WithinRel(575.0, 1e-15));
  CHECK_THAT(j.torque, WithinRel(127.0, 1e-15));
  CHECK_THAT(j.peak_torque, WithinRel(382.0, 1e-15));
  m.gear_ratio = 0.0;
  CHECK_THROWS_WITH(m.validate("joints[1].motor"), Contains("joints[1].motor.gear_ratio = 0"));
  m.gear_ratio = 100;
  m.peak_torque = 1.0;
  CHECK_THROWS_WITH(m.validate("j"), Contains("peak_torque = 1 is below rated_torque = 1.27"));
}

TEST_CASE("robot YAML: motor from the shipped Yaskawa Sigma catalogue, or given directly", "[robot][motor]") {
  const std::string dir = std::string(TRAJAN_SOURCE_DIR) + "/data/robots/";
  const std::string head = "name: motorised\nmotor_catalogue: ../motors/yaskawa_sigma.yaml\njoints:\n";
  const Robot r = io::parse_robot_yaml(
      head + "  - {a: 1, motor: {series: SGMAH, rated_torque: 1.27, gear_ratio: 100}}\n"
             "  - {a: 1, motor: {rated_speed_rpm: 1500, rated_acceleration: 1575, rated_torque: 50, gear_ratio: 50}}\n",
      dir + "motorised.yaml");
  CHECK_THAT(r.links[0].velocity_limit, WithinRel(M_PI, 1e-15));  // 3000 rpm / 100
  CHECK_THAT(r.links[0].acceleration_limit, WithinRel(575.0, 1e-15));
  CHECK_THAT(r.links[0].torque_limit, WithinRel(127.0, 1e-15));
  CHECK_THAT(r.links[1].velocity_limit, WithinRel(M_PI, 1e-15));  // 1500 rpm / 50
  CHECK_THAT(r.links[1].acceleration_limit, WithinRel(31.5, 1e-15));
  CHECK_THAT(r.links[1].torque_limit, WithinRel(2500.0, 1e-15));
  const auto message = [&](const std::string& joints) {
    try {
      (void)io::parse_robot_yaml(head + joints, dir + "motorised.yaml");
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("  - {a: 1, motor: {series: SGMAH, rated_torque: 5, gear_ratio: 100}}\n"),
             Contains("joints[0].motor.rated_torque") && Contains("outside series SGMAH's range [0.0904, 2.3727]"));
  CHECK_THAT(message("  - {a: 1, motor: {series: SGMXX, rated_torque: 1, gear_ratio: 100}}\n"),
             Contains("'SGMXX' is not in the motor catalogue"));
  CHECK_THAT(message("  - {a: 1, limits: {velocity: 2}, motor: {series: SGMAH, rated_torque: 1, gear_ratio: 10}}\n"),
             Contains("joints[0].limits.velocity") && Contains("also set by the joint's motor"));
  CHECK_THAT(message("  - {a: 1, motor: {rated_speed_rpm: 1500, rated_torque: 5, gear_ratio: 10}}\n"),
             Contains("rated_acceleration = 0: must be positive"));
}

}  // namespace
}  // namespace trajan
