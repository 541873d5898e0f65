#include "model/inverse_symbols.hpp"

#include <fmt/format.h>

namespace idapbc {

using GiNaC::ex;
using GiNaC::matrix;

InverseSymbols::InverseSymbols(const matrix& a, const std::string& base, const Symbols& q)
    : of_(a), inverse_(a.rows(), a.cols()) {
  const unsigned n = a.rows();
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j) {
      const GiNaC::realsymbol s(fmt::format("{}_{}_{}", base, i + 1, j + 1));
      inverse_(i, j) = s;
      inverse_(j, i) = s;
      symbols_.push_back(s);
      positions_.emplace_back(i, j);
    }
  for (const ex& qi : q) {
    const matrix dA = map_entries(a, [&](const ex& e) {
      return e.diff(GiNaC::ex_to<GiNaC::symbol>(qi));
    });
    derivative_.push_back(inverse_.mul(dA).mul(inverse_).mul_scalar(-1));
  }
}

bool InverseSymbols::complete(GiNaC::exmap& point) const {
  const unsigned n = of_.rows();
  matrix value(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) {
      const ex v = GiNaC::evalf(of_(i, j).subs(point, GiNaC::subs_options::no_pattern));
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        return false;
      value(i, j) = v;
    }
  try {
    const matrix inv = value.inverse(GiNaC::solve_algo::gauss);
    for (std::size_t s = 0; s < symbols_.size(); ++s) {
      const auto [i, j] = positions_[s];
      point[symbols_[s]] = GiNaC::evalf(inv(i, j));
    }
  } catch (const std::exception&) {  // singular at this point
    return false;
  }
  return true;
}

}  // namespace idapbc
