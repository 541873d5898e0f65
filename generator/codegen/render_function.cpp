#include "codegen/render_function.hpp"

#include <fmt/format.h>

#include "emit/common_numbers.hpp"
#include "emit/factored_denominators.hpp"
#include "emit/horner.hpp"
#include "emit/shared_reciprocals.hpp"
#include "emit/line_wrap.hpp"

#include <algorithm>

namespace idapbc {

using GiNaC::ex;

namespace {

// Generated lines stay within 100 columns: 2 of indent, up to 24 for the
// left-hand side (`const double t123 = `, `out.beta_hat_dot[2] = `), the
// expression, and the semicolon. Longer expressions are cut into temps.
constexpr std::size_t kMaxExpressionLength = 100 - 2 - 24 - 1;

/// A statement that is still longer than 98 columns (an n-ary sum of temps
/// has nothing left to cut) broken at the spaces around + and - (the printer
/// puts spaces nowhere else but after commas), continued 4 columns deeper.
/// The templates indent every statement by 2; comments are left whole.
std::string wrapped_statement(const std::string& statement) {
  if (statement.rfind("//", 0) == 0) return statement;
  return wrap_at_spaces(statement, 2, std::string(6, ' '));
}

struct ArgInfo {
  const char* name;
  bool is_beta;  ///< size k rather than n
};

ArgInfo info(Arg a) {
  switch (a) {
    case Arg::Q: return {"q", false};
    case Arg::QDot: return {"q_dot", false};
    case Arg::QDdot: return {"q_ddot", false};
    case Arg::P: return {"p", false};
    case Arg::BetaHat: return {"beta_hat", true};
    case Arg::Beta: return {"beta", true};
  }
  return {"?", false};
}

const Symbols& symbols_of(Arg a, const SymbolicModel& s) {
  switch (a) {
    case Arg::Q: return s.q;
    case Arg::QDot: return s.q_dot;
    case Arg::QDdot: return s.q_ddot;
    case Arg::P: return s.p;
    case Arg::BetaHat: return s.beta_hat;
    case Arg::Beta: return s.beta;
  }
  return s.q;
}

std::string cpp_type(const std::string& shape) {
  if (shape == "scalar") return "double";
  if (shape == "n") return "VecN";
  if (shape == "m") return "VecM";
  if (shape == "k") return "VecK";
  if (shape == "nn") return "MatNN";
  if (shape == "nm") return "MatNM";
  if (shape == "mn") return "MatMN";
  if (shape == "kn") return "MatKN";
  throw std::logic_error("unknown output shape " + shape);
}

bool is_vector_shape(const std::string& shape) {
  return shape == "n" || shape == "m" || shape == "k";
}

/// What the body computes: the outputs' values, or a composed function's code.
std::vector<GiNaC::matrix> body_of(const FunctionSpec& f) {
  if (!f.code.empty()) return f.code;
  std::vector<GiNaC::matrix> body;
  for (const FunctionOutput& o : f.outputs) body.push_back(o.value);
  return body;
}

/// Does the body read `syms`, or (a composed function) pass the argument `name` on?
bool uses(const FunctionSpec& f, const Symbols& syms, const SymbolicModel& s,
          const std::string& name = "") {
  for (const Call& c : f.calls)
    if (std::find(c.args.begin(), c.args.end(), name) != c.args.end()) return true;
  for (const GiNaC::matrix& value : body_of(f)) {
    if (depends_on(value, syms)) return true;
    // Through an inverse the prelude computes from M(q) (or M_d(q)).
    for (const InverseSymbols& inv : s.inverses)
      if (depends_on(value, inv.symbols()) && depends_on(inv.of(), syms)) return true;
  }
  return false;
}

/// The lvalue of entry (i, j) of output `o`, named `base`.
std::string entry(const FunctionOutput& o, const std::string& base, unsigned i, unsigned j,
                  Target target) {
  if (o.shape == "scalar") return target == Target::C ? "*" + base : base;
  if (is_vector_shape(o.shape)) return fmt::format("{}[{}]", base, i);
  if (target == Target::C) return fmt::format("{}[{}]", base, i + j * o.value.rows());
  return fmt::format("{}({}, {})", base, i, j);
}

/// Where a call keeps output `o`: "split.u0" (C++), "split_u0" (C), or the
/// result itself when the callee has one output.
std::string call_base(const Call& c, const FunctionOutput& o, Target target) {
  if (c.outputs.size() == 1) return c.result;
  return c.result + (target == Target::C ? "_" : ".") + o.name;
}

bool returns_scalar(const Call& c) {
  return c.outputs.size() == 1 && c.outputs[0].shape == "scalar";
}

/// The names of a call's output symbols: split.U1(0, 1), split_U1[2], e_H_d[0].
void add_call_names(NameTable& names, const Call& c, Target target) {
  for (const FunctionOutput& o : c.outputs) {
    const std::string base = call_base(c, o, target);
    for (unsigned i = 0; i < o.value.rows(); ++i)
      for (unsigned j = 0; j < o.value.cols(); ++j)
        names[o.value(i, j)] = o.shape == "scalar" && target == Target::C && !returns_scalar(c)
                                   ? base + "[0]"
                                   : entry(o, base, i, j, target);
  }
}

/// The statements of one call: `const VecM shaping = u_es(q, p, prm);` in
/// C++; the output arrays and `<system>_u_es(q, p, prm, shaping);` in C.
std::vector<std::string> call_statements(const Call& c, const std::string& system,
                                         Target target, const std::string& real) {
  std::vector<std::string> args = c.args;
  args.push_back("prm");
  if (target == Target::Cpp) {
    const std::string type = c.outputs.size() == 1 ? cpp_type(c.outputs[0].shape) : c.result_type;
    return {fmt::format("const {} {} = {}({});", type, c.result, c.function, fmt::join(args, ", "))};
  }
  const std::string callee = system + "_" + c.function;
  if (returns_scalar(c))
    return {fmt::format("const {} {} = {}({});", real, c.result, callee, fmt::join(args, ", "))};
  std::vector<std::string> lines;
  for (const FunctionOutput& o : c.outputs) {
    const std::string base = call_base(c, o, target);
    lines.push_back(fmt::format("{} {}[{}];", real, base,
                                std::max<unsigned>(o.value.rows() * o.value.cols(), 1)));
    args.push_back(base);
  }
  lines.push_back(fmt::format("{}({});", callee, fmt::join(args, ", ")));
  return lines;
}

}  // namespace

NameTable name_table(const SymbolicModel& s, Target target) {
  NameTable names;
  auto vec = [&](const Symbols& syms, const char* base) {
    for (std::size_t i = 0; i < syms.size(); ++i) names[syms[i]] = fmt::format("{}[{}]", base, i);
  };
  vec(s.q, "q");
  vec(s.q_dot, "q_dot");
  vec(s.q_ddot, "q_ddot");
  vec(s.p, "p");
  vec(s.beta_hat, "beta_hat");
  vec(s.beta, "beta");
  const char* member = target == Target::C ? "prm->" : "prm.";
  for (const Constant& c : s.spec->parameters) names[c.symbol] = member + c.name;
  for (const Constant& c : s.spec->gains) names[c.symbol] = member + c.name;
  for (const Constant& c : s.spec->design_constants) names[c.symbol] = member + c.name;
  for (std::size_t i = 0; i < s.gamma.size(); ++i)
    names[s.gamma[i]] = fmt::format("{}gamma[{}]", member, i);
  // The structured derivation's inverses: locals filled by inverse_prelude().
  for (const InverseSymbols& inv : s.inverses)
    for (std::size_t k = 0; k < inv.symbols().size(); ++k) {
      const auto [i, j] = inv.position(k);
      const std::string var = inverse_variable(s, inv);
      names[inv.symbols()[k]] = target == Target::C ? fmt::format("{}[{}]", var, i + j * s.n)
                                                    : fmt::format("{}({}, {})", var, i, j);
    }
  return names;
}

std::string inverse_variable(const SymbolicModel& s, const InverseSymbols& inv) {
  return inv.symbols().front().is_equal(s.M_inv(0, 0)) ? "M_inv" : "M_d_inv";
}

Language language_of(Target target, Precision precision) {
  if (target == Target::Cpp) return Language::Cpp;
  return precision == Precision::Float ? Language::CFloat : Language::C;
}

std::vector<std::string> inverse_prelude(const SymbolicModel& s, const std::vector<ex>& values,
                                         const std::string& system, Target target, bool cse,
                                         Precision precision) {
  std::vector<std::string> lines;
  const Language lang = language_of(target, precision);
  const std::string real = precision == Precision::Float ? "float" : "double";
  const NameTable names = name_table(s, target);
  for (const InverseSymbols& inv : s.inverses) {
    const bool used = std::any_of(values.begin(), values.end(), [&](const ex& v) {
      return depends_on(v, inv.symbols());
    });
    if (!used) continue;
    const std::string var = inverse_variable(s, inv);
    const std::string matrix = var.substr(0, var.size() - 4);  // "M" or "M_d"
    std::vector<ex> upper;
    for (std::size_t k = 0; k < inv.symbols().size(); ++k) {
      const auto [i, j] = inv.position(k);
      upper.push_back(inv.of()(i, j));
    }
    const StraightLine code = straight_line(horner_form(upper, lang, names), lang, names,
                                            CseOptions{cse, matrix == "M" ? "m" : "d",
                                                       kMaxExpressionLength});
    lines.push_back(fmt::format("// {0}(q), then {0}^-1 by Cholesky ({0} = {0}^T > 0 on the domain):",
                                matrix));
    lines.push_back("// the inverse is numeric, never symbolic (docs/codegen.md).");
    for (const auto& [name, value] : code.temps)
      lines.push_back(fmt::format("const {} {} = {};", real, name, value));
    const std::size_t n = s.n;
    lines.push_back(target == Target::Cpp ? fmt::format("MatNN {};", matrix)
                                          : fmt::format("{} {}[{}];", real, matrix, n * n));
    for (std::size_t k = 0; k < upper.size(); ++k) {
      const auto [i, j] = inv.position(k);
      if (target == Target::Cpp) {
        lines.push_back(fmt::format("{}({}, {}) = {};", matrix, i, j, code.outputs[k]));
        if (i != j) lines.push_back(fmt::format("{0}({1}, {2}) = {0}({2}, {1});", matrix, j, i));
      } else {
        lines.push_back(fmt::format("{}[{}] = {};", matrix, i + j * n, code.outputs[k]));
        if (i != j) lines.push_back(fmt::format("{0}[{1}] = {0}[{2}];", matrix, j + i * n, i + j * n));
      }
    }
    if (target == Target::Cpp) {
      lines.push_back(fmt::format("const MatNN {} = {}.llt().solve(MatNN::Identity());", var, matrix));
    } else {
      lines.push_back(fmt::format("{} {}[{}];", real, var, n * n));
      lines.push_back(fmt::format("{}_spd_inverse({}, {});", system, matrix, var));
    }
  }
  return lines;
}

namespace {

/// `head(params) tail` on one line when it fits in 100 columns, else one
/// parameter per line aligned after the parenthesis (or indented by 4 when
/// the head is too long for that).
std::string wrapped_signature(const std::string& head, const std::vector<std::string>& params,
                              std::size_t tail) {
  const std::string one_line = fmt::format("{}", fmt::join(params, ", "));
  if (head.size() + one_line.size() + tail <= 100) return one_line;
  std::size_t longest = 0;
  for (const std::string& p : params) longest = std::max(longest, p.size());
  const std::string indent =
      head.size() + longest + tail + 1 <= 100 ? std::string(head.size(), ' ') : "\n    ";
  const std::string separator = indent.front() == '\n' ? ",\n    " : ",\n" + indent;
  const std::string first = indent.front() == '\n' ? "\n    " : "";
  return first + fmt::format("{}", fmt::join(params, separator));
}

}  // namespace

RenderedFunction render_function(const FunctionSpec& f, const SymbolicModel& s,
                                 const std::string& system, Target target, bool cse,
                                 Precision precision) {
  const std::string real = precision == Precision::Float ? "float" : "double";
  RenderedFunction r;
  r.name = f.name;
  r.cname = system + "_" + (f.plant && f.name == "dynamics" ? "plant_dynamics" : f.name);
  r.brief = f.brief;
  r.equation = f.equation;

  // Signature: the declared inputs, then the parameters (and, in C, the outputs).
  std::vector<std::string> params, unused;
  for (Arg a : f.args) {
    const ArgInfo ai = info(a);
    const bool used = uses(f, symbols_of(a, s), s, ai.name);
    if (!used) unused.push_back(ai.name);
    if (target == Target::Cpp)
      params.push_back(fmt::format("{}const {}& {}", used ? "" : "[[maybe_unused]] ",
                                   ai.is_beta ? "VecK" : "VecN", ai.name));
    else  // restrict and the length, in C99's array-parameter syntax (controller.h's macros)
      params.push_back(fmt::format("const {} {}[IDAPBC_RESTRICT IDAPBC_LENGTH({})]", real, ai.name,
                                   std::max<std::size_t>(ai.is_beta ? s.k : s.n, 1)));
  }
  Symbols constants = s.parameters;
  constants.insert(constants.end(), s.gains.begin(), s.gains.end());
  constants.insert(constants.end(), s.gamma.begin(), s.gamma.end());
  const bool prm_used = !f.calls.empty() || uses(f, constants, s);
  if (target == Target::Cpp) {
    params.push_back(fmt::format("{}const Params& prm", prm_used ? "" : "[[maybe_unused]] "));
  } else {
    params.push_back(fmt::format("const {}_params* prm", system));
    if (!prm_used) unused.push_back("prm");
  }
  const bool single = f.outputs.size() == 1;
  const bool returns_scalar = single && f.outputs[0].shape == "scalar";
  if (target == Target::C && !returns_scalar)
    for (const FunctionOutput& o : f.outputs)
      params.push_back(fmt::format("{} {}[IDAPBC_RESTRICT IDAPBC_LENGTH({})]", real, o.name,
                                   std::max<unsigned>(o.value.rows() * o.value.cols(), 1)));

  if (target == Target::Cpp)
    r.return_type = single ? cpp_type(f.outputs[0].shape) : f.result_type;
  else
    r.return_type = returns_scalar ? real : "void";
  // The templates print `inline RET name(` (C++) or `RET cname(` (C), then
  // `) {` or `);`.
  r.signature = wrapped_signature(
      target == Target::Cpp ? "inline " + r.return_type + " " + r.name + "("
                            : r.return_type + " " + r.cname + "(",
      params, 3);

  // Body: temps shared by all outputs, then every entry of every output.
  // A composed function first calls the functions it is made of.
  std::vector<ex> values;
  for (const GiNaC::matrix& value : body_of(f))
    for (unsigned i = 0; i < value.rows(); ++i)
      for (unsigned j = 0; j < value.cols(); ++j) values.push_back(value(i, j));
  const Language lang = language_of(target, precision);
  NameTable names = name_table(s, target);
  for (const Call& c : f.calls) add_call_names(names, c, target);
  // Denominators kept factored (a law's one expanded fraction written in
  // powers of its denominator), nested, every negative power of a base from
  // one reciprocal, numbers shared by terms multiplied once, then shared.
  const StraightLine code = straight_line(
      take_out_numbers(share_reciprocals(horner_form(factor_denominators(values, lang, names),
                                                     lang, names),
                                         lang, names),
                       lang, names),
      lang, names, CseOptions{cse, "t", kMaxExpressionLength});

  if (target == Target::C)
    for (const std::string& u : unused) r.statements.push_back(fmt::format("(void){};", u));
  for (const Call& c : f.calls)
    for (const std::string& line : call_statements(c, system, target, real))
      r.statements.push_back(wrapped_statement(line));
  for (std::string& line : inverse_prelude(s, values, system, target, cse, precision))
    r.statements.push_back(wrapped_statement(line));
  for (const auto& [name, value] : code.temps)
    r.statements.push_back(wrapped_statement(fmt::format("const {} {} = {};", real, name, value)));
  if (returns_scalar) {
    r.statements.push_back(wrapped_statement(fmt::format("return {};", code.outputs[0])));
    return r;
  }
  if (target == Target::Cpp) r.statements.push_back(fmt::format("{} out;", r.return_type));
  std::size_t next = 0;
  for (const FunctionOutput& o : f.outputs) {
    const std::string base =
        target == Target::C ? o.name : (single ? std::string("out") : "out." + o.name);
    for (unsigned i = 0; i < o.value.rows(); ++i)
      for (unsigned j = 0; j < o.value.cols(); ++j)
        r.statements.push_back(wrapped_statement(
            fmt::format("{} = {};", entry(o, base, i, j, target), code.outputs[next++])));
  }
  if (target == Target::Cpp) r.statements.push_back("return out;");
  return r;
}

RenderedStruct render_struct(const FunctionSpec& f) {
  RenderedStruct st{f.result_type, f.name, {}};
  for (const FunctionOutput& o : f.outputs) st.fields.push_back({cpp_type(o.shape), o.name});
  return st;
}

}  // namespace idapbc
