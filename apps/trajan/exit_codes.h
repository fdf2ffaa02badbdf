#pragma once

#include <functional>
#include <string>

namespace trajan::cli {

// DESIGN.md, "CLI": 0 success, 2 bad input, 3 a solver did not converge, 1 anything else; and 128 + the signal
// number (130 SIGINT, 143 SIGTERM) when a run was interrupted (interruption.h).
enum ExitCode : int { kSuccess = 0, kFailure = 1, kBadInput = 2, kNotConverged = 3 };

// Runs a subcommand, turning the project's exceptions into their exit codes and messages on stderr; a run that
// received SIGINT or SIGTERM ends with the interruption's code and message.
int run_reporting_errors(const std::function<int()>& command);

// Runs `command`; an InvalidInput whose message does not start with `path` gets it as a prefix (the generators and
// optimisers name the quantity, waypoint and joint, not the file they came from).
int naming_file(const std::string& path, const std::function<int()>& command);

}  // namespace trajan::cli
