# Task space: a pose problem (R^3 x SO(3)). The orientation goes from identity to exp([0.6, 0.4, 0.4]^) in 1 s
# (the rotation of the notes' SO(3) example; here starting and ending at rest), through one via pose.
name: so3-cubic-through-a-via-pose
poses:
  - {t: 0.0, position: [0.5, 0.0, 0.4], quaternion: [1, 0, 0, 0]}
  - {t: 1.0, position: [0.5, 0.2, 0.5], quaternion: [0.9238795325112867, 0, 0, 0.3826834323650898]}
  - {t: 2.0, position: [0.4, 0.3, 0.3], quaternion: [0.9161973637310121, 0.2915719582489423, 0.1943813054992949, 0.1943813054992949]}
profile: se3-cubic
sample_rate: 100
