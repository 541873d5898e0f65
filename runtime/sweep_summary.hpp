// What a sweep reports: summary.json (outcomes and metric statistics per
// controller, the certified estimate against the simulated basin, adaptive
// against standard point by point) and one line for the terminal. A pure
// function of sweep.json and the rows, so a merge of shards reports the same.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sweep_record.hpp"
#include "sweep_store.hpp"

namespace idapbc::runtime {

/// summary.json's content. `records` are all the runs, sorted by index.
nlohmann::json sweep_summary(const SweepMeta& meta, const std::vector<RunRecord>& records);

/// "441 runs; standard: 200 converged, 20 left_domain; paper: ...;
/// certified c = 9.99: 57 of 57 standard nominal runs inside converged".
std::string sweep_summary_line(const nlohmann::json& summary);

}  // namespace idapbc::runtime
