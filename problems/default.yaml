# The default demo: a 6-joint arm through two via points under per-joint speed, acceleration and jerk ratings.
# `trajan generate`: time-synchronised lines with double-S (jerk-limited) blends passing near the via points;
# profile double-s-stop stops at each of them instead.
name: default-6dof-pick-and-place
units: deg
limits:
  velocity: [150, 150, 180, 300, 300, 400]           # deg/s
  acceleration: [400, 400, 500, 800, 800, 1000]      # deg/s^2
  jerk: [3000, 3000, 4000, 8000, 8000, 10000]        # deg/s^3
waypoints:
  - q: [0, -30, 60, 0, 45, 0]
  - q: [45, -10, 40, 30, 60, 90]
  - q: [90, -20, 70, -20, 30, 180]
  - q: [120, -45, 90, 0, 45, 90]
profile: double-s
sample_rate: 1000
# `trajan optimise` (issue 3): minimum time through the via points without stopping, seeded by double-S moves
# stopping at each via point (the seed must pass them).
optimise:
  objective: min-time
  seed: double-s-stop
  solver: ipopt
