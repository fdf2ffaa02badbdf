# PUMA 560 pick-and-place: generate a double-S move, then check its torques and how a controller tracks it.
#   build/trajan generate problems/puma560_simulate.yaml --output puma.csv
#   build/trajan torques puma.csv --robot data/robots/puma560.yaml --output puma_tau.csv
#   build/trajan simulate problems/puma560_simulate.yaml --trajectory puma.csv --log puma_log.csv
name: puma560-pick-and-place
units: deg
robot: ../data/robots/puma560.yaml
limits:
  velocity: [120, 120, 150, 250, 250, 300]
  acceleration: [300, 300, 400, 600, 600, 800]
  jerk: [2000, 2000, 3000, 5000, 5000, 6000]
waypoints:
  - q: [0, 45, -180, 0, 45, 0]
  - q: [60, 30, -150, 20, 60, 90]
  - q: [90, 60, -200, -20, 30, 180]
profile: double-s
sample_rate: 500
simulate:
  controller: computed-torque
  kp: [400, 400, 400, 200, 200, 200]   # N m/rad per unit inertia: computed torque closes e'' + Kv e' + Kp e = 0
  kv: [40, 40, 40, 28, 28, 28]
  model_error: 0.1                      # the controller's inertial parameters are 10 % high
  control_rate: 1000                    # Hz, zero-order hold
