// The one exception type of code emission.
#pragma once

#include <stdexcept>

namespace idapbc {

/// Thrown for anything the emitter cannot turn into correct code: a node the
/// printer does not support, a symbol without a name, a malformed template.
/// The message names the offending expression or template. Emitting nothing
/// is always preferred to emitting wrong code.
class CodegenError : public std::runtime_error {
 public:
  using runtime_error::runtime_error;
};

}  // namespace idapbc
