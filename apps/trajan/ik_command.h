#pragma once

#include <CLI/CLI.hpp>

namespace trajan::cli {

// `trajan ik ROBOT poses.csv [--output joints.csv] [--tool x,y,z] [--seed q1,...]`: joint angles for each pose of
// an orientation CSV (t,x,y,z,qw,qx,qy,qz), each solved by IK seeded by the previous solution, and joint velocities
// by the inverse Jacobian of the tool twist.
void add_ik_command(CLI::App& app, int& exit_code);

}  // namespace trajan::cli
