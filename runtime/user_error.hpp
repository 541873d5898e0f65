// The runtime's exception for what the user can act on: an option value, a
// scenario name, an initial state outside the domain, an output folder that
// cannot be written, a generated system that does not compile or load. The
// command line reports it as bad input (exit 2, docs/spec-format.md "Exit
// codes"); any other exception that reaches main() is a bug in idapbc (exit 3).
#pragma once

#include <stdexcept>

namespace idapbc::runtime {

class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace idapbc::runtime
