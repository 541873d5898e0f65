// The C target in single precision (`idapbc generate --target c --precision
// float`), generated at build time for every shipped system and compiled
// with -Wdouble-promotion -Werror: every function against GiNaC's value at
// the agreement points, with the largest error printed (relative to the
// expression's magnitude, as the double tests measure it).
#include <iostream>

#include "ball_and_beam_controller.h"
#include "cart_pole_controller.h"
#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "generated_agreement.hpp"
#include "inertia_wheel_pendulum_controller.h"
#include "pvtol_controller.h"
#include "spec/spec_loader.hpp"

using namespace idapbc;

namespace {

// Float has 24 bits (6e-8); the laws are a few hundred operations deep.
constexpr double kFloatTolerance = 1e-4;

void check_float(const std::string& system, const std::map<std::string, agreement::Impl>& impls) {
  const Spec spec = load_spec(std::string(IDAPBC_SOURCE_DIR) + "/systems/" + system + ".toml");
  const Verification v = verify(spec);
  REQUIRE(v.report.passed());
  double worst = 0;
  agreement::require_agreement(function_table(v), v.model, impls, 50, kFloatTolerance, &worst);
  std::cout << system << ": float C code within " << worst
            << " of the magnitude of every output at 50 points (double: 1e-12)\n";
  CHECK(worst > 0);  // float really differs from the exact values
}

}  // namespace

TEST_CASE("float C code agrees with GiNaC to float accuracy", "[generated][float]") {
  check_float("ball_and_beam", AGREEMENT_C_IMPLS_T(ball_and_beam, 2, 1, 4, float));
  check_float("cart_pole", AGREEMENT_C_IMPLS_T(cart_pole, 2, 1, 3, float));
  check_float("inertia_wheel_pendulum", AGREEMENT_C_IMPLS_T(inertia_wheel_pendulum, 2, 1, 3, float));
  check_float("pvtol", AGREEMENT_C_IMPLS_T(pvtol, 3, 2, 3, float));
}
