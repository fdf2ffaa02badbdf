#include "trajan/core/interruption.h"

#include <csignal>

namespace trajan {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void on_stop_signal(int signal) { received = signal; }

}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action: the process ends at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A write beyond the file-size limit (ulimit -f) then fails with EFBIG, which the writer reports and cleans up
  // after, instead of SIGXFSZ ending the process with its temporary file left behind.
  signal(SIGXFSZ, SIG_IGN);
}

bool stop_requested() { return received != 0; }
int stop_signal() { return received; }
void request_stop(int signal) { received = signal; }

std::string stop_signal_name() {
  switch (received) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(received);
  }
}

}  // namespace trajan
