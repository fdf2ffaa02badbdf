# The PUMA 560 running a mill program as CAM software writes it (issue 21): a program number, a tool change, the
# modal resets, a work offset (G54), a tool length offset (G43 H1), spindle and coolant words, a dwell, arcs (G2 G3
# with I J and R) and a drilling cycle (G81). The words that do not move the tool are reported as events at their
# line and time; the dwell is a stop; the arcs become points within arc_tolerance of their circles.
#   build/trajan generate problems/puma560_mill.yaml --output mill.csv
name: puma560-mill
robot: ../data/robots/puma560.yaml
gcode: puma560_mill.nc
work_offsets:
  G54: [596.3, -150.05, -14.35]   # mm, base frame: the program's origin
tools:
  1: {length: 0}                  # mm: the robot file's tool frame is already the tool tip
arc_tolerance: 0.01               # mm
units: deg
limits:
  velocity: [120, 120, 150, 250, 250, 300]
  acceleration: [300, 300, 400, 600, 600, 800]
  jerk: [2000, 2000, 3000, 5000, 5000, 6000]
waypoints:                        # the program's points replace these: the current posture, as start and goal
  - q: [0, 45, -180, 0, 45, 0]
  - q: [0, 45, -180, 0, 45, 0]
profile: quintic
sample_rate: 500
