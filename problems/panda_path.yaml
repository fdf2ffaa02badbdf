# Time-optimal motion along a path (issue 21): the Franka Panda's joint path through three postures, parameterised
# in minimum time under Franka's published joint velocity and acceleration limits and the URDF's torque (effort)
# limits, friction included:
#   build/trajan optimise problems/panda_path.yaml --output panda_path.csv
# (`generate` runs the quintic spline through the same waypoints, with times chosen from the limits.)
name: panda-path
robot: ../data/robots/panda.urdf
limits:
  velocity: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]   # rad/s
  acceleration: [15, 7.5, 10, 12.5, 15, 20, 20]              # rad/s^2
waypoints:
  - q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]
  - q: [1.2, -0.3, 0.4, -1.8, 0.3, 1.9, 0.2]
  - q: [2.0, 0.4, -0.2, -1.2, -0.4, 2.4, 1.2]
profile: quintic
sample_rate: 1000
optimise:
  objective: path-min-time
