#include "exit_codes.h"

#include <exception>
#include <iostream>

#include "trajan/core/error.h"
#include "trajan/io/atomic_file.h"

namespace trajan::cli {

int run_reporting_errors(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InvalidInput& e) {
    std::cerr << "trajan: error: " << e.what() << "\n";
    return kBadInput;
  } catch (const io::OutputError& e) {
    std::cerr << "trajan: error: " << e.what() << "\n";
    return kFailure;
  } catch (const std::exception& e) {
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
