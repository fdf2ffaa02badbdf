# The notes' "cubic interpolation with 3 via points" setting: compare approaches 1-3 with --profile
# cubic-heuristic (approach 2) and cubic (approach 3, continuous acceleration). Times given.
name: cubic-3-via-points
waypoints:
  - {q: [0.0], t: 0}
  - {q: [2.0], t: 2}
  - {q: [12.0], t: 4}
  - {q: [5.0], t: 8}
  - {q: [8.0], t: 10}
profile: cubic
sample_rate: 100
