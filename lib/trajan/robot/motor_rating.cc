#include "trajan/robot/motor_rating.h"

#include <cmath>
#include <sstream>

#include "trajan/core/error.h"

namespace trajan {

void MotorRating::validate(const std::string& field) const {
  const auto positive = [&](double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      std::ostringstream m;
      m << field << "." << name << " = " << value << ": must be positive and finite";
      throw InvalidInput(m.str());
    }
  };
  positive(rated_speed_rpm, "rated_speed_rpm");
  positive(rated_acceleration, "rated_acceleration");
  positive(rated_torque, "rated_torque");
  positive(gear_ratio, "gear_ratio");
  if (max_speed_rpm != 0.0 && !(max_speed_rpm >= rated_speed_rpm)) {
    std::ostringstream m;
    m << field << ".max_speed_rpm = " << max_speed_rpm << " is below rated_speed_rpm = " << rated_speed_rpm;
    throw InvalidInput(m.str());
  }
  if (peak_torque != 0.0 && !(peak_torque >= rated_torque)) {
    std::ostringstream m;
    m << field << ".peak_torque = " << peak_torque << " is below rated_torque = " << rated_torque;
    throw InvalidInput(m.str());
  }
}

JointRatings joint_ratings(const MotorRating& m) {
  constexpr double kRpm = 2.0 * M_PI / 60.0;  // [rad/s per rpm]
  return {m.rated_speed_rpm * kRpm / m.gear_ratio, m.max_speed_rpm * kRpm / m.gear_ratio,
          m.rated_acceleration / m.gear_ratio, m.rated_torque * m.gear_ratio, m.peak_torque * m.gear_ratio};
}

}  // namespace trajan
