#pragma once

// Interruption by SIGINT or SIGTERM (issue 8). The handler only records the signal; long computations poll
// stop_requested() and end early (Ipopt, NLopt and CVODES stop with their own "user stop" status), AtomicOutputs
// refuses to commit, and the CLI exits with 128 + the signal number and a message. So a killed run leaves no partial
// file. A second signal ends the process at once (the default action), between whole files.

#include <stdexcept>
#include <string>

namespace trajan {

// Installs the handlers for SIGINT and SIGTERM, and ignores SIGXFSZ (once, from main).
void install_stop_handlers();
bool stop_requested();
int stop_signal();  // the signal received, 0 when none
// "SIGINT" / "SIGTERM" / "signal N".
std::string stop_signal_name();
// As if `signal` had been received; 0 clears the request (tests).
void request_stop(int signal);

// Thrown where a computation or a commit sees the stop.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted by " + stop_signal_name()) {}
};

}  // namespace trajan
