// The emit stage: GiNaC expressions to C++/C code, templates to files.
//   expression_printer  one expression as code (language.hpp: targets, names)
//   straight_line       several outputs with common subexpressions as temps
//   horner              nested form of expanded sums (fewer operations)
//   number_literal      double literals; exact_constant: folding 1/3, sqrt(2), pi
//   escaping            string literals and comment text; identifiers: names
//   template_renderer   mustache templates, strict and unescaped
//   atomic_files        all-or-nothing output; unified_diff: what would change
#pragma once

#include "emit/atomic_files.hpp"
#include "emit/codegen_error.hpp"
#include "emit/escaping.hpp"
#include "emit/exact_constant.hpp"
#include "emit/expression_printer.hpp"
#include "emit/horner.hpp"
#include "emit/identifiers.hpp"
#include "emit/language.hpp"
#include "emit/number_literal.hpp"
#include "emit/straight_line.hpp"
#include "emit/template_renderer.hpp"
#include "emit/unified_diff.hpp"
