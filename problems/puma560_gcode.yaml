# The PUMA 560 following G-code: the waypoint is the arm's current posture (the IK seed; the tool keeps its
# orientation where the program gives no A B C), the limits are the drives'.
#   build/trajan generate problems/puma560_gcode.yaml --gcode problems/puma560_square.nc --robot data/robots/puma560.yaml
name: puma560-gcode
units: deg
limits:
  velocity: [120, 120, 150, 250, 250, 300]
  acceleration: [300, 300, 400, 600, 600, 800]
  jerk: [2000, 2000, 3000, 5000, 5000, 6000]
waypoints:
  - q: [0, 45, -180, 0, 45, 0]
  - q: [0, 45, -180, 0, 45, 0]
profile: quintic
sample_rate: 500
