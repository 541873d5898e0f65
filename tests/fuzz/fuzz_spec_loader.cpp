// libFuzzer harness: the spec loader on arbitrary bytes (fuzz_targets.hpp).
// Built with -DIDAPBC_FUZZ=ON (clang); scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  idapbc::fuzz::load_spec_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
