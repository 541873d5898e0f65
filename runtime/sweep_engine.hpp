// One run of a sweep, from its index to its row: the setup, the closed loop
// integrated with the one loaded system table (rows folded into metrics,
// none kept), the outcome. Safe to call from many threads at once: each
// call has its own ClosedLoop.
#pragma once

#include <cstddef>

#include "sweep_certificate.hpp"
#include "sweep_plan.hpp"
#include "sweep_record.hpp"
#include "sweep_runs.hpp"

namespace idapbc::runtime {

/// Everything the runs of one plan share, computed once.
class SweepContext {
 public:
  /// Validates the plan (validate_plan) and computes the certificate for the
  /// base setup's parameters. Throws UserError for a bad plan.
  SweepContext(const idapbc_system& system, SweepPlan plan);
  SweepContext(const SweepContext&) = delete;
  SweepContext& operator=(const SweepContext&) = delete;

  const idapbc_system& system() const { return system_; }
  const SweepPlan& plan() const { return plan_; }
  const RunSetup& base() const { return base_; }
  const RunEnumeration& runs() const { return runs_; }
  const RecordLayout& layout() const { return layout_; }
  const BasinCertificate& certificate() const { return certificate_; }

 private:
  const idapbc_system& system_;
  SweepPlan plan_;
  RunSetup base_;
  RunEnumeration runs_;
  RecordLayout layout_;
  BasinCertificate certificate_;
};

/// The layout of `plan`'s rows for `system`.
RecordLayout record_layout(const idapbc_system& system, const SweepPlan& plan);

/// Run `index`: never throws for a run that fails; a refused setup is an
/// Invalid row, any other exception an Error row, each with its reason.
RunRecord run_one(const SweepContext& context, std::size_t index);

/// H_d at (q0, p0 = M(q0) q_dot0) of `setup`.
double initial_energy(const idapbc_system& system, const RunSetup& setup);

}  // namespace idapbc::runtime
