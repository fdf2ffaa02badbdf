# The fuzzer's find of 2026-12-17: no acceleration limit, a boundary velocity (double-s missed its goal).
name: x
limits: {velocity: [4], jerk: [30]}
waypoints:
  - {q: [0], qd: [1]}
  - {q: [10]}
profile: double-s
