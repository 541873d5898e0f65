// Loading a system spec (systems/*.toml, format in docs/spec-format.md):
// TOML is parsed with source regions, every name is checked, every
// expression is parsed into GiNaC against the symbols its field may use,
// and the structural conditions of docs/mathematics.md §2-§4 that can be checked
// before any derivation (sizes, symmetry, skewness, rank of G, Phi affine in
// the accelerations) are enforced.
#pragma once

#include "spec/input_limits.hpp"

#include <cstddef>
#include <string>

#include "spec/spec.hpp"

namespace idapbc {

/// The largest spec file load_spec reads (1 MiB; the reference spec is 6 kB).
inline constexpr std::size_t kMaxSpecBytes = limits::kSpecBytes;

/// Reads and validates the spec file at `path`, which must be a regular file
/// of at most kMaxSpecBytes. Throws InputError for any bad input, a file that
/// cannot be read included (with the system's reason); the message points
/// at the offending TOML value.
Spec load_spec(const std::string& path);

/// The same from the spec's text; `path` names it in messages.
Spec load_spec_text(const std::string& text, const std::string& path);

}  // namespace idapbc
