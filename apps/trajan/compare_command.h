#pragma once

#include <CLI/CLI.hpp>

namespace trajan::cli {

// `trajan compare PROBLEM.yaml [--profiles a,b,...] [--robot R] [--controller C] --out DIR`: every chosen generator
// and optimiser on the same problem, with a report CSV, each trajectory, plots and an HTML page.
void add_compare_command(CLI::App& app, int& exit_code);

}  // namespace trajan::cli
