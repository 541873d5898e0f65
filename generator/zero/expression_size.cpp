#include "zero/expression_size.hpp"

namespace idapbc {

std::size_t expression_size(const GiNaC::ex& e, std::size_t ceiling) {
  std::size_t count = 0;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (++count > ceiling) break;
  return count;
}

}  // namespace idapbc
