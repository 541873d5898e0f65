#include "emit/straight_line.hpp"

#include <cctype>
#include <functional>
#include <map>
#include <set>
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

  void count(const ex& output) {
    output_ = output;
    operand(output);
  }
  /// The node an output prints as (the negated node for -a*b), or the
  /// output itself.
  ex root_of(const ex& output) const {
    const auto it = roots_.find(output);
    return it == roots_.end() ? output : it->second;
  }
  int uses(const ex& e) const { return uses_.at(e); }
  /// The counted nodes a node's printed code reads directly (its operands as
  /// printed, through negations), in printing order.
  const std::vector<ex>& children(const ex& e) const {
    static const std::vector<ex> none;
    const auto it = children_.find(e);
    return it == children_.end() ? none : it->second;
  }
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
    if (!parents_.empty()) children_[parents_.back()].push_back(e);
    else roots_.emplace(output_, e);
    if (first_use) {
      parents_.push_back(e);
      render(e);
      parents_.pop_back();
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
  bool multiplies_large_powers() const override { return true; }

 private:
  PlainPrinter& plain_;
  std::map<ex, int, GiNaC::ex_is_less> uses_;
  std::map<ex, std::vector<ex>, GiNaC::ex_is_less> children_;
  std::vector<ex> parents_;
  std::vector<ex> post_order_;
  std::map<ex, ex, GiNaC::ex_is_less> roots_;
  ex output_;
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
  bool multiplies_large_powers() const override { return true; }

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

  // Temps: every node used more than once, and, when a line would be too
  // long, the longest operand of the node that prints it (repeatedly, so a
  // long expression is cut at its natural levels: terms, factors, calls).
  std::set<ex, GiNaC::ex_is_less> forced;
  std::vector<ex> shared;
  std::map<ex, std::string, GiNaC::ex_is_less> temp_names;
  // Calls of the math library (sin, asinh, ...) are hoisted: each is a temp,
  // and they and what their arguments need come first. A call clobbers
  // every floating-point register, so whatever is computed before it and
  // used after it is saved to the stack and loaded again; computed first,
  // the calls leave only their own results to save.
  std::set<ex, GiNaC::ex_is_less> hoisted;
  const std::function<void(const ex&)> hoist = [&](const ex& e) {
    if (!hoisted.insert(e).second) return;
    for (const ex& child : counter.children(e)) hoist(child);
  };
  for (const ex& e : counter.post_order())
    if (detail::is_library_call(e)) {
      forced.insert(e);
      hoist(e);
    }
  const auto choose_temps = [&] {
    shared.clear();
    temp_names.clear();
    std::vector<ex> later;
    for (const ex& e : counter.post_order())
      if (counter.uses(e) > 1 || forced.count(e)) (hoisted.count(e) ? shared : later).push_back(e);
    shared.insert(shared.end(), later.begin(), later.end());
    for (size_t i = 0; i < shared.size(); ++i)
      temp_names.emplace(shared[i], options.prefix + std::to_string(i));
  };
  choose_temps();
  if (options.max_expression_length > 0) {
    // Each round forces at least one new temp, and there are finitely many
    // nodes, so this ends; a line that has no operand left to cut stays long.
    for (bool changed = true; changed;) {
      changed = false;
      TempPrinter printer(lang, names, plain, temp_names);
      std::vector<ex> roots = shared;
      roots.insert(roots.end(), outputs.begin(), outputs.end());
      for (const ex& root : roots) {
        const bool is_temp = temp_names.count(root) > 0;
        const std::string text = is_temp ? printer.render(root).text : printer.use(root).text;
        if (text.size() <= options.max_expression_length) continue;
        // The longest operand, as printed, that is not a temp yet.
        const ex* longest = nullptr;
        size_t longest_size = 0;
        for (const ex& child : counter.children(is_temp ? root : counter.root_of(root))) {
          if (temp_names.count(child) || is_trivial(child)) continue;
          const size_t size = printer.render(child).text.size();
          if (size > longest_size) {
            longest_size = size;
            longest = &child;
          }
        }
        if (longest && forced.insert(*longest).second) changed = true;
      }
      if (changed) choose_temps();
    }
  }
  check_temp_names(options, names, shared.size());

  TempPrinter printer(lang, names, plain, temp_names);
  // A temp's own definition is rendered, not looked up, and only reads temps
  // that finished evaluating before it in post order.
  for (const ex& e : shared) code.temps.emplace_back(temp_names.at(e), printer.render(e).text);
  for (const ex& output : outputs) code.outputs.push_back(printer.use(output).text);
  return code;
}

}  // namespace idapbc
