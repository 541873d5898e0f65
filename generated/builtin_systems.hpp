// The systems compiled into the idapbc runtime from generated/.
#pragma once

#include <vector>

#include "system_abi.h"

namespace idapbc {

/// Entry functions of every shipped system, in name order.
const std::vector<idapbc_system_fn>& builtin_systems();

}  // namespace idapbc
