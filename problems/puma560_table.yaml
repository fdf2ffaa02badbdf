# The PUMA 560 draws a 10 cm line on a table while pressing 10 N (the notes' Problem 3, hybrid position/force
# control, issue 19). The line is a G-code program solved by the robot's inverse kinematics; the table is a compliant
# plane at the program's height; the controller's model is 5 % off.
#   build/trajan generate problems/puma560_table.yaml --output line.csv
#   build/trajan simulate problems/puma560_table.yaml --trajectory line.csv --log table_log.csv --summary table.csv
name: puma560-table-line
robot: ../data/robots/puma560.yaml
gcode: puma560_table_line.nc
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
simulate:
  controller: hybrid-selection    # Raibert & Craig: position along the table, force along its normal
  kp: [10000, 10000, 10000]       # [N/m] tool position along the table
  kv: [300, 300, 300]             # [N s/m] tool damping (along the normal too)
  kf: 1.0                         # force error gain
  ki: 20                          # [1/s] its integral
  model_error: 0.05               # the controller's inertial parameters are 5 % high
  control_rate: 1000              # [Hz] zero-order hold
  environment:
    type: compliant-plane
    point: [0.5963, -0.15005, -0.01435]   # [m] the table top, where the program's line lies
    normal: [0, 0, 1]
    stiffness: 2.0e4              # [N/m] table and tool together
    damping: 200                  # [N s/m]
    friction: 0.1                 # Coulomb coefficient along the table
    desired_force: 10             # [N] pressed into the table
    force_ramp: 0.05              # [s] (slower, the 5 % heavy model lifts the tool off first)
