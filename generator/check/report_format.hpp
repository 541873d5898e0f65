// How a CheckReport reaches people (text, --show, --latex) and machines (--json).
#pragma once

#include <string>

#include "check/verification.hpp"

namespace idapbc {

/// One line per check: "PASS  <title>  <figure>  [<method>]", details indented
/// below, and a closing count line (with the run time unless `with_timing` is
/// false, as in the report committed beside generated code).
std::string format_report_text(const CheckReport& report, bool with_timing = true);
/// The same content as JSON (stable keys: system, passed, seconds, checks[]).
std::string format_report_json(const CheckReport& report);
/// The derived expressions (J2, u_es, u_di, u_di*, the law, the remainder),
/// one per line, in GiNaC's plain or LaTeX notation.
std::string format_shown(const CheckReport& report, bool latex);

}  // namespace idapbc
