#include "spec/value_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "spec/exact_number.hpp"
#include "spec/toml_access.hpp"

namespace idapbc {
namespace {

std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string number_text(const toml::node& node) {
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return fmt::format("{}", f->get());
  return {};
}

void check_size(const Spec& spec, const toml::node& node, std::string_view what,
                std::size_t got, std::size_t size, std::string_view size_name) {
  if (got != size)
    spec.fail(loc_of(spec, node), fmt::format("{} must have {} entr{} ({}), got {}", what, size,
                                              size == 1 ? "y" : "ies", size_name, got));
}

}  // namespace

double constant_from_text(std::string_view text, std::string_view what,
                          const SymbolTable& symbols) {
  const GiNaC::ex value = parse_expression(text, ExpressionField{std::string(what), {}}, symbols);
  const GiNaC::ex number = value.evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(number) || !GiNaC::ex_to<GiNaC::numeric>(number).is_real())
    throw std::domain_error(fmt::format("{} does not evaluate to a real number", in_quotes(what)));
  const GiNaC::numeric& exact = GiNaC::ex_to<GiNaC::numeric>(number);
  double x = exact.to_double();
  if (x == 0 && !exact.is_zero()) {
    // CLN flushes a subnormal result to 0 (1e-310 would read as 0): go
    // through the decimal text, which strtod rounds to the subnormal.
    std::ostringstream text;
    text << exact;
    x = std::strtod(text.str().c_str(), nullptr);
  }
  if (!std::isfinite(x)) throw std::domain_error(in_quotes(what) + " is out of double range");
  return x;
}

std::string ParsedMatrix::text(std::size_t row, std::size_t col) const {
  const toml::node& node = *entries.at(row).at(col);
  if (const auto* s = node.as_string()) return s->get();
  return number_text(node);
}

GiNaC::ex ValueReader::expression(const toml::node& node, const ExpressionField& field) const {
  if (const auto* i = node.as_integer()) return GiNaC::numeric(static_cast<long>(i->get()));
  if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get()))
      spec_.fail(loc_of(spec_, node), "entries of " + in_quotes(field.name) + " must be finite");
    return exact_double(f->get());
  }
  if (const auto* s = node.as_string()) {
    try {
      return parse_expression(s->get(), field, symbols_);
    } catch (const ExpressionError& e) {
      spec_.fail(char_loc(spec_, node, e.offset()), e.what());
    }
  }
  spec_.fail(loc_of(spec_, node), "entries of " + in_quotes(field.name) + " must be strings or numbers");
}

SpecExpr ValueReader::scalar(const toml::node& node, const ExpressionField& field,
                             std::string key) const {
  if (!node.is_string() && !node.is_number())
    spec_.fail(loc_of(spec_, node), in_quotes(field.name) + " must be a string or a number");
  SpecExpr out;
  out.value = expression(node, field);
  out.loc = loc_of(spec_, node);
  out.key = std::move(key);
  out.text = node.is_string() ? node.as_string()->get() : number_text(node);
  return out;
}

ParsedMatrix ValueReader::matrix(const toml::node& node, const ExpressionField& field,
                                 std::string key, std::size_t rows, std::size_t cols,
                                 std::string_view shape) const {
  const std::string type_error =
      in_quotes(field.name) + " must be an array of rows, each an array of strings or numbers";
  const toml::array& outer = expect_array(spec_, node, field.name,
                                          "an array of rows, each an array of strings or numbers");
  ParsedMatrix out;
  for (const auto& row : outer) {
    const auto* entries = row.as_array();
    if (!entries) spec_.fail(loc_of(spec_, row), type_error);
    if (!out.entries.empty() && entries->size() != out.entries.front().size())
      spec_.fail(loc_of(spec_, row),
                 fmt::format("row {} of {} has {} entries, but row 1 has {}", out.entries.size() + 1,
                             field.name, entries->size(), out.entries.front().size()));
    out.entries.emplace_back();
    for (const auto& entry : *entries) out.entries.back().push_back(&entry);
  }
  const std::size_t got_cols = out.entries.empty() ? 0 : out.entries.front().size();
  // An empty array is the one way to write a 0 x cols matrix (k = 0).
  const bool shape_ok = out.entries.size() == rows && (rows == 0 || got_cols == cols);
  if (!shape_ok)
    spec_.fail(loc_of(spec_, node), fmt::format("{} must be {} x {} ({}), got {} x {}", field.name,
                                                rows, cols, shape, out.entries.size(), got_cols));

  out.matrix.value = GiNaC::matrix(rows, cols);
  for (std::size_t i = 0; i < rows; ++i)
    for (std::size_t j = 0; j < cols; ++j)
      out.matrix.value(i, j) = expression(*out.entries[i][j], field);
  out.matrix.loc = loc_of(spec_, node);
  out.matrix.key = std::move(key);
  return out;
}

std::vector<GiNaC::ex> ValueReader::vector(const toml::node& node, const ExpressionField& field,
                                           std::size_t size, std::string_view size_name) const {
  const toml::array& items =
      expect_array(spec_, node, field.name, "an array of strings or numbers");
  check_size(spec_, node, field.name, items.size(), size, size_name);
  std::vector<GiNaC::ex> out;
  for (const auto& item : items) out.push_back(expression(item, field));
  return out;
}

double ValueReader::constant(const toml::node& node, std::string_view what) const {
  const double x = any_constant(node, what);
  // The checks compute with a spec's values in CLN's double floats, which
  // raise "floating point underflow" on a subnormal (--set, which only the
  // runtime reads, still takes them).
  if (x != 0 && std::fabs(x) < std::numeric_limits<double>::min())
    spec_.fail(loc_of(spec_, node),
               fmt::format("{} = {} is subnormal: give 0 or at least {} in magnitude",
                           in_quotes(what), x, std::numeric_limits<double>::min()));
  return x;
}

double ValueReader::any_constant(const toml::node& node, std::string_view what) const {
  if (const auto* i = node.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) spec_.fail(loc_of(spec_, node), in_quotes(what) + " must be finite");
    return f->get();
  }
  if (!node.is_string())
    spec_.fail(loc_of(spec_, node),
               in_quotes(what) + " must be a number or a string with a constant expression");
  try {
    return constant_from_text(node.as_string()->get(), what, symbols_);
  } catch (const ExpressionError& e) {
    spec_.fail(char_loc(spec_, node, e.offset()), e.what());
  } catch (const std::domain_error& e) {
    spec_.fail(loc_of(spec_, node), e.what());
  }
}

std::vector<double> ValueReader::constants(const toml::node& node, std::string_view what,
                                           std::size_t size, std::string_view size_name) const {
  const toml::array& items = expect_array(spec_, node, what, "an array of numbers");
  check_size(spec_, node, what, items.size(), size, size_name);
  std::vector<double> out;
  for (const auto& item : items) {
    if (!item.is_number() && !item.is_string())
      spec_.fail(loc_of(spec_, item), in_quotes(what) + " must be an array of numbers");
    out.push_back(constant(item, what));
  }
  return out;
}

std::pair<double, double> ValueReader::interval(const toml::node& node,
                                                std::string_view what) const {
  const auto* items = node.as_array();
  const auto is_value = [](const toml::node& item) { return item.is_number() || item.is_string(); };
  if (!items || items->size() != 2 || !is_value(*items->get(0)) || !is_value(*items->get(1)))
    spec_.fail(loc_of(spec_, node), in_quotes(what) + " must be an array of 2 numbers");
  const double lo = constant(*items->get(0), what);
  const double hi = constant(*items->get(1), what);
  if (!(lo < hi))
    spec_.fail(loc_of(spec_, node), fmt::format("{} must have lo < hi, got [{}, {}]", in_quotes(what), lo, hi));
  return {lo, hi};
}

}  // namespace idapbc
