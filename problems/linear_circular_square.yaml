# Linear with circular blends in task space (R^3, metres): a square at z = 0.3 with a rise, each corner rounded by an
# arc of radius 0.05 m; the speed profile keeps every axis within 0.25 m/s and 1 m/s^2 (`trajan generate`).
name: linear-circular-square
limits:
  velocity: [0.25, 0.25, 0.25]       # m/s per axis
  acceleration: [1.0, 1.0, 1.0]      # m/s^2 per axis
waypoints:
  - q: [0.4, -0.2, 0.3]
  - q: [0.6, -0.2, 0.3]
  - q: [0.6, 0.2, 0.3]
  - q: [0.4, 0.2, 0.4]
  - q: [0.4, -0.2, 0.3]
profile: linear-circular
blend: {radius: 0.05}
sample_rate: 500
