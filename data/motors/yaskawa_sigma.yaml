# Yaskawa Sigma (Σ) series servo motors: the table of the lecture notes (chapter 5, "Main constraints on trajectory
# generation"), as a motor catalogue for robot files (motor_catalogue: ../motors/yaskawa_sigma.yaml, then per joint
# motor: {series: SGMAH, rated_torque: 1.3, gear_ratio: 100}). Torque ranges are the notes' lb-in converted to N m
# (1 lb-in = 0.112984829 N m); a joint's rated_torque must lie in its series' range.
source: ../shared/seed/manipulator-control-notes.md, "Yaskawa Σ series motor specification"
series:
  SGMAH: {capacity: small, inertia: low, rated_torque: [0.0904, 2.3727], peak_torque: [0.2825, 7.1180],
          rated_speed_rpm: 3000, max_speed_rpm: 5000, rated_acceleration: 57500, power_w: [30, 750]}
  SGMPH: {capacity: small, inertia: medium, rated_torque: [0.3164, 4.7454], peak_torque: [0.9491, 14.2361],
          rated_speed_rpm: 3000, max_speed_rpm: 5000, rated_acceleration: 38500, power_w: [100, 1500]}
  SGMSH: {capacity: medium, inertia: low, rated_torque: [3.1862, 15.8179], peak_torque: [9.5359, 47.6796],
          rated_speed_rpm: 3000, max_speed_rpm: 5000, rated_acceleration: 12780, power_w: [1000, 5000]}
  SGMGH: {capacity: medium, inertia: medium, rated_torque: [3.1636, 95.4722], peak_torque: [8.9258, 224.6138],
          rated_speed_rpm: 1500, max_speed_rpm: 3000, rated_acceleration: 1575, power_w: [500, 15000]}
  SGMBH: {capacity: large, inertia: medium, rated_torque: [139.9882, 350.2530], peak_torque: [279.9764, 691.4672],
          rated_speed_rpm: 1500, max_speed_rpm: 2000, rated_acceleration: 1780, power_w: [22000, 55000]}
