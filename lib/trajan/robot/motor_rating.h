#pragma once

// Joint limits from motor data (the notes' constraints 1-2 "rated speed, rated acceleration" come from the drives):
// a motor's ratings at its shaft and the gear ratio N (motor turns per joint turn) give the joint's
//   velocity = rated speed 2 pi / 60 / N,  acceleration = rated acceleration / N,  torque = rated torque N
// (losses in the gear neglected, so the torque is an upper bound of what the joint gets).

#include <string>

namespace trajan {

struct MotorRating {
  double rated_speed_rpm = 0.0;     // [rpm] continuous
  double max_speed_rpm = 0.0;       // [rpm] peak; 0 when not given
  double rated_acceleration = 0.0;  // [rad/s^2] at the motor shaft
  double rated_torque = 0.0;        // [N m] continuous, at the motor shaft
  double peak_torque = 0.0;         // [N m]; 0 when not given
  double gear_ratio = 1.0;          // motor turns per joint turn, > 0

  // Throws InvalidInput naming `field` and the value unless speeds, acceleration, torques and ratio are positive
  // (max speed and peak torque, when given, not below their rated values).
  void validate(const std::string& field) const;
};

struct JointRatings {
  double velocity = 0.0;      // [rad/s] continuous
  double max_velocity = 0.0;  // [rad/s] peak (0 when the motor's max speed is not given)
  double acceleration = 0.0;  // [rad/s^2]
  double torque = 0.0;        // [N m] continuous
  double peak_torque = 0.0;   // [N m] (0 when not given)
};

JointRatings joint_ratings(const MotorRating& motor);

}  // namespace trajan
