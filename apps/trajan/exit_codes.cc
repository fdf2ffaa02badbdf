#include "exit_codes.h"

#include <exception>
#include <iostream>

#include "trajan/core/error.h"
#include "trajan/core/interruption.h"
#include "trajan/io/atomic_file.h"

namespace trajan::cli {

namespace {

// A run that was asked to stop says so, whatever it returned: its solvers ended early and it wrote nothing.
int interrupted() {
  std::cerr << "trajan: interrupted by " << stop_signal_name()
            << ": stopped early; outputs are written whole or not at all, and none was written after the signal\n";
  return 128 + stop_signal();
}

}  // namespace

int run_reporting_errors(const std::function<int()>& command) {
  try {
    const int code = command();
    return stop_requested() ? interrupted() : code;
  } catch (const Interrupted&) {
    return interrupted();
  } catch (const InvalidInput& e) {
    std::cerr << "trajan: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const io::OutputError& e) {
    std::cerr << "trajan: error: " << e.what() << "\n";
    return kFailure;
  } catch (const std::exception& e) {
    if (stop_requested()) return interrupted();  // a solver's own failure on being stopped
    std::cerr << "trajan: internal error: " << e.what() << "\n";
    return kFailure;
  }
}

int naming_file(const std::string& path, const std::function<int()>& command) {
  try {
    return command();
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw InvalidInput(path + ": " + what);
  }
}

}  // namespace trajan::cli
