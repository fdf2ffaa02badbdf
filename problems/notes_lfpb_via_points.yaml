# The notes' worked example "LFPB with 3 via points": theta_0 = 1, theta_f = 2.5, via points 2, 0.8, 1.2 one second
# apart, blend acceleration 4. Expected: t_b0 = 0.29, v_01 = 1.17, ..., t_3f = 0.44 (see tests/profiles).
name: notes-lfpb-3-via-points
blend_acceleration: [4]
limits:
  acceleration: [4]
waypoints:
  - {q: [1.0], t: 0}
  - {q: [2.0], t: 1}
  - {q: [0.8], t: 2}
  - {q: [1.2], t: 3}
  - {q: [2.5], t: 4}
profile: lfpb
sample_rate: 100
