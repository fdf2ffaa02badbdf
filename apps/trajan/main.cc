// trajan: offline trajectory generation and analysis for robot manipulators. One binary, one subcommand per job.

#include <CLI/CLI.hpp>

#include "batch_command.h"
#include "compare_command.h"
#include "exit_codes.h"
#include "generate_command.h"
#include "identify_command.h"
#include "ik_command.h"
#include "optimise_command.h"
#include "simulate_command.h"
#include "trajan/core/interruption.h"

int main(int argc, char** argv) {
  trajan::install_stop_handlers();
  CLI::App app{"trajan: trajectories for robot manipulators, generated, checked against joint limits and written "
               "as CSV"};
  app.set_version_flag("--version", "trajan 0.1.0");
  app.require_subcommand(1);
  int exit_code = trajan::cli::kSuccess;
  trajan::cli::add_generate_command(app, exit_code);
  trajan::cli::add_optimise_command(app, exit_code);
  trajan::cli::add_compare_command(app, exit_code);
  trajan::cli::add_batch_command(app, exit_code);
  trajan::cli::add_ik_command(app, exit_code);
  trajan::cli::add_simulate_command(app, exit_code);
  trajan::cli::add_torques_command(app, exit_code);
  trajan::cli::add_identify_command(app, exit_code);
  trajan::cli::add_excite_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // CLI11 answers --help and --version with success; any other parse error is bad input.
    return code == 0 ? trajan::cli::kSuccess : trajan::cli::kBadInput;
  }
  return exit_code;
}
