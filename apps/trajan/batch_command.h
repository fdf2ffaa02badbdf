#pragma once

#include <CLI/CLI.hpp>

namespace trajan::cli {

// `trajan batch MANIFEST|GLOB [--jobs N] [--shard I/N] --out DIR`: many problems, each in its own trajan process,
// in parallel; one summary CSV whose rows do not depend on N.
void add_batch_command(CLI::App& app, int& exit_code);

}  // namespace trajan::cli
