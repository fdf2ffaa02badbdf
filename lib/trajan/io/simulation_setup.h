#pragma once

// The problem YAML's robot and simulate sections (issue 4):
//   robot: ../data/robots/puma560.yaml     # relative to the problem file; .urdf for URDF
//   simulate:
//     controller: computed-torque          # none | pd | computed-torque | augmented-pd | workspace-pd |
//                                          # augmented-workspace-pd | adaptive-computed-torque
//     kp: [100, 100, 100, 50, 50, 50]      # one number or one per joint (per task axis) [SI: N m/rad, ...]
//     kv: [20, 20, 20, 14, 14, 14]
//     task_axes: [x, y, z]                 # workspace controllers
//     adaptation_gain: 1.0                 # adaptive: Gamma^-1 = gain I
//     model_error: 0.1                     # the controller's model: inertial parameters scaled by 1 + error
//     model: other_robot.yaml              # ... or a second robot file (not both)
//     control_rate: 1000                   # [Hz] zero-order hold; 0 (default) = continuous
//     saturate: true                       # clamp torques at the robot's torque limits
//     method: bdf                          # bdf | adams
//     rtol: 1.0e-8
//     atol: 1.0e-10
//     initial_q: [...]                     # problem units; default: the trajectory's first sample
//     initial_qd: [...]

#include <string>

#include "trajan/control/controller.h"
#include "trajan/robot/robot_model.h"
#include "trajan/simulate/simulator.h"

namespace trajan::io {

struct SimulationSetup {
  Robot plant;
  Robot model;  // what the controller believes
  ControllerSettings controller;
  SimulationOptions options;
  bool has_simulate_section = false;  // the problem has a simulate: section (compare then simulates by default)
};

// Whether the problem file names a robot (robot:). Throws InvalidInput when the file cannot be read as YAML.
bool problem_names_robot(const std::string& problem_path);

// Reads the robot and simulate sections of a problem file (the robot may also come from `robot_override`).
// Throws InvalidInput naming the file, field and value.
SimulationSetup load_simulation_setup(const std::string& problem_path, const std::string& robot_override = "");

}  // namespace trajan::io
