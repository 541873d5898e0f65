// Code of the structured derivation (M^-1 and M_d^-1 by Cholesky at every
// call), generated at build time and compiled here with -Werror, C++ and
// C99:
//  - the ball and beam generated with --derivation structured, against
//    GiNaC's evaluation of the *symbolic* derivation's closed forms (an
//    independent derivation of the same laws);
//  - the 3-link chain of bench/specs (structured by default), against
//    GiNaC's evaluation of its own expressions and against the physics:
//    the nominal closed loop equals the target port-Hamiltonian dynamics.
#include <Eigen/Dense>

#include "ball_and_beam_controller.h"
#include "ball_and_beam_controller.hpp"
#include "ball_and_beam_plant.hpp"
#include "check/report_format.hpp"
#include "check/verification.hpp"
#include "codegen/function_table.hpp"
#include "generated_agreement.hpp"
#include "nlink3_controller.h"
#include "nlink3_controller.hpp"
#include "nlink3_plant.hpp"
#include "spec/spec_loader.hpp"

using namespace idapbc;
namespace bb = idapbc::ball_and_beam;
namespace chain = idapbc::nlink3;

namespace {

const Verification& ball_and_beam_symbolic() {
  static const Spec spec = load_spec(std::string(IDAPBC_SOURCE_DIR) + "/systems/ball_and_beam.toml");
  static const Verification v = [] {
    CheckOptions symbolic;
    symbolic.derivation = Derivation::Symbolic;
    return verify(spec, symbolic);
  }();
  return v;
}

const Verification& chain_verified() {
  static const Spec spec = load_spec(std::string(IDAPBC_SOURCE_DIR) + "/bench/specs/nlink3.toml");
  static const Verification v = verify(spec);
  return v;
}

}  // namespace

TEST_CASE("structured ball and beam code equals the symbolic derivation (C++, C99)",
          "[generated][structured]") {
  const Verification& v = ball_and_beam_symbolic();
  REQUIRE(v.report.passed());
  REQUIRE_FALSE(v.model.structured);
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_CPP_IMPLS(bb), 100);
  agreement::require_agreement(function_table(v), v.model,
                               AGREEMENT_C_IMPLS(ball_and_beam, 2, 1, 4), 100);
}

TEST_CASE("3-link chain code agrees with GiNaC (C++, C99)", "[generated][structured]") {
  const Verification& v = chain_verified();
  INFO(format_report_text(v.report));
  REQUIRE(v.report.passed());
  REQUIRE(v.model.structured);
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_CPP_IMPLS(chain), 100);
  agreement::require_agreement(function_table(v), v.model, AGREEMENT_C_IMPLS(nlink3, 3, 2, 3),
                               100);
}

TEST_CASE("3-link chain: nominal closed loop equals the target port-Hamiltonian dynamics",
          "[generated][structured][physics]") {
  agreement::require_target_dynamics(chain_verified().model, chain::Params{}, &chain::plant::dynamics,
                                     &chain::plant::momentum_rate, &chain::u_standard,
                                     &chain::energy);
}
