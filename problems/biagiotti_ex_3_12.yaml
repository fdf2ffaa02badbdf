# Biagiotti & Melchiorri 2008, Ex 3.12: state to state, q0 = 0 -> q1 = 10 with v0 = 7.5, v1 = 0. The book's
# double-S takes 2.6667 s (`trajan generate --profile double-s-book`); the time optimum under the same limits is
# 1.7542 s (`trajan generate`, profile double-s: the jerk-limited state-to-state solver).
name: biagiotti-ex-3-12
limits: {velocity: 10, acceleration: 10, jerk: 30}
waypoints:
  - {q: [0], qd: [7.5]}
  - {q: [10], qd: [0]}
profile: double-s
optimise: {objective: min-time, seed: double-s}
