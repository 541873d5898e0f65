// libFuzzer harness: parse_expression alone on arbitrary text
// (fuzz_targets.hpp). Reaches the scanner, the cost estimate and GiNaC's
// parser faster than the whole loader. Built with -DIDAPBC_FUZZ=ON (clang);
// scripts/fuzz.sh runs it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  idapbc::fuzz::parse_expression_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
