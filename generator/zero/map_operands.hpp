// A lambda-friendly front end to GiNaC's map(): rebuilds a node from mapped
// operands through GiNaC's own constructors, so the result is evaluated and
// canonical again (let_op alone would leave sums unsorted).
#pragma once

#include <ginac/ginac.h>

#include <utility>

namespace idapbc {

/// e with each operand x replaced by f(x); e itself when it has no operands.
template <class F>
GiNaC::ex map_operands(const GiNaC::ex& e, F f) {
  struct Adapter : GiNaC::map_function {
    explicit Adapter(F& fn) : fn(fn) {}
    GiNaC::ex operator()(const GiNaC::ex& x) override { return fn(x); }
    F& fn;
  } adapter(f);
  return e.map(adapter);
}

}  // namespace idapbc
