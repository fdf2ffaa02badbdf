#pragma once

#include <stdexcept>
#include <string>

namespace trajan {

// The one exception type for bad input (DESIGN.md, "Errors"): its message names the quantity, the index or joint,
// the value and the rule broken. Numerical non-convergence is never an exception; it is reported in a Summary.
class InvalidInput : public std::runtime_error {
 public:
  explicit InvalidInput(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace trajan
