// Text rules shared by the command-line options: --set, --axis and the
// numeric options of simulate and sweep read their values the same way.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace idapbc::cli {

// `text` without its leading and trailing blanks (spaces and tabs).
std::string trim_blanks(const std::string& text);

// A plain decimal, the number syntax of a spec: CLI11 alone would take
// "inf", "nan" and "0x10" for --rtol, --atol, --rate, --tolerance.
const CLI::Validator& decimal_validator();

}  // namespace idapbc::cli
