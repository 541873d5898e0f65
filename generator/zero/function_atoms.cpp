#include "zero/function_atoms.hpp"

#include <utility>

#include "zero/map_operands.hpp"
#include "zero/positivity.hpp"

namespace idapbc {

FunctionAtoms::FunctionAtoms(ArgumentMap map_argument) : map_argument_(std::move(map_argument)) {}

GiNaC::ex FunctionAtoms::atomize(const GiNaC::ex& e) {
  using namespace GiNaC;
  if (is_a<symbol>(e) || is_a<numeric>(e)) return e;
  if (is_a<constant>(e)) return atom_for(e);
  if (is_a<function>(e)) {
    ex call = map_operands(e, [this](const ex& arg) { return map_argument_(arg); });
    // The call may evaluate to something else with the new arguments
    // (asinh(0) = 0, sin(x + Pi) = -sin(x)).
    return is_a<function>(call) ? atom_for(call) : atomize(call);
  }
  if (is_a<add>(e) || is_a<mul>(e) || is_a<power>(e)) {
    return map_operands(e, [this](const ex& x) { return atomize(x); });
  }
  return atom_for(e);  // anything else is opaque to the simplifier
}

GiNaC::ex FunctionAtoms::restore(const GiNaC::ex& e) const {
  return e.subs(call_of_atom_, GiNaC::subs_options::no_pattern);
}

GiNaC::ex FunctionAtoms::atom_for(const GiNaC::ex& call) {
  using namespace GiNaC;
  auto found = atom_of_call_.find(call);
  if (found != atom_of_call_.end()) return found->second;
  ex atom;
  if (is_provably_positive(call)) {
    atom = possymbol();
  } else if (is_provably_real(call)) {
    atom = realsymbol();
  } else {
    atom = symbol();
  }
  atom_of_call_.emplace(call, atom);
  call_of_atom_.emplace(atom, call);
  return atom;
}

}  // namespace idapbc
