#include "sweep_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace idapbc::runtime {

namespace {

// min, median, mean, max of the finite values; null without any.
nlohmann::json statistics(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double x) { return !std::isfinite(x); }),
      values.end());
  if (values.empty()) return nullptr;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  double sum = 0;
  for (double x : values) sum += x;  // sorted: the same order whoever computed the rows
  return {{"count", n},
          {"min", values.front()},
          {"median", median},
          {"mean", sum / static_cast<double>(n)},
          {"max", values.back()}};
}

bool completed(const RunRecord& r) {
  return r.outcome == Outcome::Converged || r.outcome == Outcome::Settled ||
         r.outcome == Outcome::Unsettled;
}

// Converged to q*, or settled elsewhere: a settling time that means something.
bool at_rest(const RunRecord& r) {
  return r.outcome == Outcome::Converged || r.outcome == Outcome::Settled;
}

}  // namespace

nlohmann::json sweep_summary(const SweepMeta& meta, const std::vector<RunRecord>& records) {
  const std::vector<std::string> controllers = meta.json.at("controllers");
  nlohmann::json per_controller = nlohmann::json::object();
  for (const std::string& name : controllers) {
    std::map<Outcome, int> counts;
    std::vector<double> settling, settling_at_rest;
    std::vector<std::vector<double>> peaks(meta.layout.inputs.size());
    int runs = 0;
    for (const RunRecord& r : records) {
      if (r.controller != name) continue;
      ++runs;
      ++counts[r.outcome];
      if (r.outcome == Outcome::Converged) settling.push_back(r.settling_time);
      if (at_rest(r)) settling_at_rest.push_back(r.settling_time);
      if (completed(r))
        for (std::size_t j = 0; j < peaks.size(); ++j) peaks[j].push_back(r.peak_abs_u[j]);
    }
    nlohmann::json outcomes = nlohmann::json::object();
    for (Outcome o : kOutcomes) outcomes[outcome_name(o)] = counts[o];
    nlohmann::json peak = nlohmann::json::object();
    for (std::size_t j = 0; j < peaks.size(); ++j)
      peak[meta.layout.inputs[j]] = statistics(peaks[j]);
    per_controller[name] = {{"runs", runs},
                            {"outcomes", outcomes},
                            {"settling_time_of_converged", statistics(settling)},
                            {"settling_time_at_rest", statistics(settling_at_rest)},
                            {"peak_abs_u_of_completed", peak}};
  }

  // The certified estimate against the simulated basin.
  nlohmann::json certificate = meta.json.at("certificate");
  if (certificate.at("available").get<bool>()) {
    int inside = 0, inside_converged = 0, inside_completed = 0, outside = 0, outside_converged = 0;
    for (const RunRecord& r : records) {
      if (r.in_certified < 0) continue;
      const bool converged = r.outcome == Outcome::Converged;
      (r.in_certified ? inside : outside) += 1;
      (r.in_certified ? inside_converged : outside_converged) += converged;
      inside_completed += r.in_certified && completed(r);
    }
    nlohmann::json fraction = nullptr;
    if (inside > 0) fraction = static_cast<double>(inside_converged) / inside;
    certificate["comparison"] = {
        {"what",
         "standard runs on the nominal plant (beta_true = 0, the certificate's "
         "parameters, continuous control), by initial H_d against c"},
        {"runs_inside", inside},
        // What the certificate proves: none of these leaves the domain or fails.
        {"completed_inside", inside_completed},
        // What it promises only as t -> infinity (LaSalle): converged by t_end.
        {"converged_inside", inside_converged},
        {"fraction_converged_inside", fraction},
        {"runs_outside", outside},
        {"converged_outside", outside_converged}};
  }

  // Each adaptive law against the standard controller at the same point
  // (the controller is the innermost axis: a point's runs are neighbours).
  nlohmann::json versus = nlohmann::json::object();
  const std::size_t per_point = controllers.size();
  const auto standard = std::find(controllers.begin(), controllers.end(), "standard");
  std::map<std::size_t, const RunRecord*> by_index;
  for (const RunRecord& r : records) by_index[r.index] = &r;
  if (standard != controllers.end())
    for (std::size_t c = 0; c < per_point; ++c) {
      if (controllers[c] == "standard") continue;
      const std::size_t s = static_cast<std::size_t>(standard - controllers.begin());
      int both = 0, adaptive_only = 0, standard_only = 0, neither = 0, adaptive_faster = 0;
      std::vector<double> difference;
      for (const auto& [index, r] : by_index) {
        if (index % per_point != c) continue;
        const auto other = by_index.find(index - c + s);
        if (other == by_index.end()) continue;
        const bool a = at_rest(*r), b = at_rest(*other->second);
        if (a && b) {
          ++both;
          difference.push_back(r->settling_time - other->second->settling_time);
          adaptive_faster += r->settling_time < other->second->settling_time;
        } else if (a) {
          ++adaptive_only;
        } else if (b) {
          ++standard_only;
        } else {
          ++neither;
        }
      }
      versus[controllers[c]] = {{"what",
                                 "settling times where both came to rest (converged "
                                 "or settled), adaptive minus standard"},
                                {"both_at_rest", both},
                                {"only_adaptive_at_rest", adaptive_only},
                                {"only_standard_at_rest", standard_only},
                                {"neither_at_rest", neither},
                                {"adaptive_settles_sooner", adaptive_faster},
                                {"settling_time_difference", statistics(difference)}};
    }

  return {{"plan_hash", meta.hash},
          {"system", meta.json.at("system")},
          {"scenario", meta.json.at("scenario")},
          {"runs", records.size()},
          {"tolerance", meta.json.at("tolerance")},
          {"controllers", per_controller},
          {"certificate", certificate},
          {"adaptive_minus_standard", versus}};
}

std::string sweep_summary_line(const nlohmann::json& summary) {
  std::string line = fmt::format("{} runs", summary.at("runs").get<std::size_t>());
  for (const auto& [name, c] : summary.at("controllers").items()) {
    std::string counts;
    for (const auto& [outcome, count] : c.at("outcomes").items())
      if (count.get<int>() > 0)
        counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", count.get<int>(), outcome);
    line += fmt::format("; {}: {}", name, counts.empty() ? "no runs" : counts);
  }
  const nlohmann::json& cert = summary.at("certificate");
  if (cert.at("available").get<bool>()) {
    line += fmt::format("; certified H_d < {:.6g}", std::stod(cert.at("c").get<std::string>()));
    const nlohmann::json& cmp = cert.at("comparison");
    if (cmp.at("runs_inside").get<int>() > 0)
      line += fmt::format(
          ": of {} standard nominal runs starting inside, {} stayed in the domain, {} converged",
          cmp.at("runs_inside").get<int>(), cmp.at("completed_inside").get<int>(),
          cmp.at("converged_inside").get<int>());
  }
  return line;
}

}  // namespace idapbc::runtime
