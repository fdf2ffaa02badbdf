# Found by this fuzzer: a blend acceleration so high that the start blend (1.3e-50 s) cannot be resolved.
name: notes-lfpb-3-via-points
blend_acceleration: [7.8e49]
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
