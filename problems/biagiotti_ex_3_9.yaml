# Biagiotti & Melchiorri 2008, Example 3.9: double-S from q0 = 0, v0 = 1 to q1 = 10 at rest,
# vmax = 5, amax = 10, jmax = 30. Book: Ta = 0.7333, Tv = 1.1433, Td = 0.8333, T = 2.7100.
name: biagiotti-example-3.9
limits: {velocity: [5], acceleration: [10], jerk: [30]}
waypoints:
  - {q: [0], qd: [1]}
  - {q: [10]}
profile: double-s
