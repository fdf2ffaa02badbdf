# The PUMA 560 following G-code: the program's points, solved by the robot's inverse kinematics, are the waypoints;
# the waypoint given is the arm's current posture (the IK seed; the tool keeps its orientation where the program
# gives no A B C), the limits are the drives'. Paths are relative to this file; --gcode and --robot override them.
#   build/trajan generate problems/puma560_gcode.yaml
#   build/trajan optimise problems/puma560_gcode.yaml
name: puma560-gcode
robot: ../data/robots/puma560.yaml
gcode: puma560_square.nc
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
