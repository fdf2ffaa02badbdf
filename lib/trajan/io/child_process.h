#pragma once

// Running another program and waiting for it (gnuplot for the plots, trajan itself for each problem of a batch).

#include <filesystem>
#include <string>
#include <vector>

namespace trajan::io {

// Starts argv[0] (searched in PATH unless it contains a '/') with stdout and stderr written to `output`; returns
// its exit status, 128 + the signal number when a signal ended it (also stored in *signal, else 0 there), or -1
// when it could not be started.
int run_process(const std::vector<std::string>& argv, const std::filesystem::path& output, int* signal = nullptr);

// Sends `signal` to every process run_process is waiting for (a batch passes its interruption on).
void signal_running_children(int signal);

}  // namespace trajan::io
