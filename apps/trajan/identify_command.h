#pragma once

#include <CLI/CLI.hpp>

namespace trajan::cli {

// `trajan identify --robot ROBOT --log LOG.csv [--validate LOG2.csv] [--output identified.yaml] [--report r.csv]`
void add_identify_command(CLI::App& app, int& exit_code);

// `trajan excite --robot ROBOT [--harmonics 5] [--period 10] --output excite.csv`
void add_excite_command(CLI::App& app, int& exit_code);

}  // namespace trajan::cli
