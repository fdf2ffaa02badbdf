name: motorised
joints:
  - {a: 1, alpha: 0.5, mass: 2, motor: {rated_speed_rpm: 1500, max_speed_rpm: 3000, rated_acceleration: 1575, rated_torque: 50, peak_torque: 150, gear_ratio: 50}}
  - {a: 0.5, d: 0.1, mass: 1, motor: {rated_speed_rpm: 3000, rated_acceleration: 57500, rated_torque: 1.27, gear_ratio: 100}}
