units: deg
limits: {velocity: [90, 90], acceleration: [180, 200], jerk: [900, 1000]}
waypoints:
  - {q: [0, 10], t: 0}
  - {q: [30, -20], t: 1.5, qd: [10, 0]}
  - {q: [60, 40], t: 3}
profile: linear-quintic
blend: {duration: 0.3}
optimise: {objective: time-jerk, weights: {time: 1, jerk: 0.1}, solver: nlopt:slsqp, seed: double-s-stop}
