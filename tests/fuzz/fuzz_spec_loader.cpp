// libFuzzer harness: the spec loader (toml++, the guards, every value reader
// and the expression parser) on arbitrary bytes. Bad input must end in
// InputError; anything else escaping, a crash, a sanitizer report, a hang or
// a large allocation is a bug. Build with -DIDAPBC_FUZZ=ON (clang);
// scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "spec/spec_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    idapbc::load_spec_text(text, "fuzz.toml");
  } catch (const idapbc::InputError&) {
    // the expected outcome for almost every input
  }
  return 0;
}
