#include "emit/straight_line.hpp"

#include <cctype>
#include <map>
#include <string>

#include "emit/code_printer.hpp"
#include "emit/codegen_error.hpp"
#include "emit/exact_constant.hpp"
#include "emit/identifiers.hpp"

namespace idapbc {
namespace {

using detail::Code;
using detail::CodePrinter;
using detail::PlainPrinter;
using GiNaC::ex;

/// Nodes that never get a temp: a symbol or number costs nothing to repeat.
bool is_trivial(const ex& e) { return GiNaC::is_a<GiNaC::symbol>(e) || is_exact_constant(e); }

/// First pass: walks the printed operands of all outputs exactly as the
/// printer visits them, counting the uses of each node. A node is descended
/// into on its first use only: its operands are used once by it, however many
/// times it is used itself.
class UseCounter final : public CodePrinter {
 public:
  UseCounter(Language lang, const NameTable& names, PlainPrinter& plain)
      : CodePrinter(lang, names), plain_(plain) {}

  void count(const ex& output) { operand(output); }
  int uses(const ex& e) const { return uses_.at(e); }
  /// Every counted node, in the order its evaluation completes.
  const std::vector<ex>& post_order() const { return post_order_; }

 protected:
  // The text printed in this pass is never used: only the traversal matters.
  Code operand(const ex& e) override {
    if (is_trivial(e)) return {};
    if (is_negative_term(e)) {
      // A negation only flips the sign of its operand, whose uses are what counts.
      render(e);
      return {};
    }
    const auto [entry, first_use] = uses_.try_emplace(e, 0);
    ++entry->second;
    if (first_use) {
      render(e);
      post_order_.push_back(e);
    }
    return {};
  }
  // A division counts as a use of the reciprocal 1/D, which uses D: a
  // reciprocal used twice becomes a temp, and the divisions multiply by it.
  Code divide(const ex& denominator) override {
    operand(GiNaC::pow(denominator, -1));
    return {};
  }
  const std::string& order_key(const ex& e) override { return plain_.order_key(e); }

 private:
  PlainPrinter& plain_;
  std::map<ex, int, GiNaC::ex_is_less> uses_;
  std::vector<ex> post_order_;
};

/// Second pass: prints with the shared nodes replaced by their temp names.
class TempPrinter final : public CodePrinter {
 public:
  TempPrinter(Language lang, const NameTable& names, PlainPrinter& plain,
              const std::map<ex, std::string, GiNaC::ex_is_less>& temps)
      : CodePrinter(lang, names), plain_(plain), temps_(temps) {}

  /// Code that reads `e`: its temp if it has one.
  Code use(const ex& e) { return operand(e); }

 protected:
  Code operand(const ex& e) override {
    const auto temp = temps_.find(e);
    if (temp != temps_.end()) return {temp->second, detail::Binding::Atom};
    return render(e);
  }
  Code divide(const ex& denominator) override {
    const auto temp = temps_.find(GiNaC::pow(denominator, -1));
    if (temp != temps_.end()) return {"*" + temp->second, detail::Binding::Product};
    return CodePrinter::divide(denominator);
  }
  const std::string& order_key(const ex& e) override { return plain_.order_key(e); }

 private:
  PlainPrinter& plain_;
  const std::map<ex, std::string, GiNaC::ex_is_less>& temps_;
};

/// The identifier a name table entry starts with: "prm" for "prm.L".
std::string leading_identifier(const std::string& text) {
  size_t end = 0;
  while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_')) ++end;
  return text.substr(0, end);
}

void check_temp_names(const CseOptions& options, const NameTable& names, size_t count) {
  if (!is_c_identifier(options.prefix + "0"))
    throw CodegenError("invalid temporary prefix \"" + options.prefix + "\": it must start an identifier");
  const std::string& prefix = options.prefix;
  for (const auto& [symbol, text] : names) {
    const std::string name = leading_identifier(text);
    // Does `name` look like prefix<digits> with a number we hand out?
    if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if ((digits.size() > 1 && digits[0] == '0') || digits.size() > 9) continue;
    if (std::stoul(digits) < count)
      throw CodegenError("temporary " + name + " would shadow the name table entry \"" + text +
                         "\"; choose another CseOptions::prefix");
  }
}

}  // namespace

StraightLine straight_line(const std::vector<ex>& outputs, Language lang, const NameTable& names,
                           const CseOptions& options) {
  PlainPrinter plain(lang, names);
  StraightLine code;
  if (!options.enabled) {
    for (const ex& output : outputs) code.outputs.push_back(plain.code(output).text);
    return code;
  }

  UseCounter counter(lang, names, plain);
  for (const ex& output : outputs) counter.count(output);

  std::vector<ex> shared;
  for (const ex& e : counter.post_order())
    if (counter.uses(e) > 1) shared.push_back(e);
  check_temp_names(options, names, shared.size());

  std::map<ex, std::string, GiNaC::ex_is_less> temp_names;
  for (size_t i = 0; i < shared.size(); ++i) temp_names.emplace(shared[i], options.prefix + std::to_string(i));

  TempPrinter printer(lang, names, plain, temp_names);
  // A temp's own definition is rendered, not looked up, and only reads temps
  // that finished evaluating before it in post order.
  for (const ex& e : shared) code.temps.emplace_back(temp_names.at(e), printer.render(e).text);
  for (const ex& output : outputs) code.outputs.push_back(printer.use(output).text);
  return code;
}

}  // namespace idapbc
