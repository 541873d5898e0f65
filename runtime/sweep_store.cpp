#include "sweep_store.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "output_file.hpp"
#include "user_error.hpp"

namespace idapbc::runtime {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "idapbc sweep 1";
constexpr int kMapPoints = 81;  // per side of the certified-set map drawn on basin figures

// The shortest text that reads back as x (the sweep's JSON keeps numbers as text).
std::string round_trip_text(double x) { return fmt::format("{}", x); }

nlohmann::json named(const idapbc_named& x) {
  return {{"name", x.name}, {"label", x.label}, {"unit", x.unit}};
}

// A person's name for an axis, with its unit.
nlohmann::json axis_json(const idapbc_system& system, const Axis& axis) {
  std::string label = axis.name, unit;
  if (const auto entry = vector_entry(axis.name)) {
    const int i = entry->second;
    if (entry->first == "q0") {
      label = fmt::format("{}(0), {}", system.coordinates[i].name, system.coordinates[i].label);
      unit = system.coordinates[i].unit;
    } else if (entry->first == "q_dot0") {
      label = fmt::format("{}_dot(0)", system.coordinates[i].name);
      unit = std::string(system.coordinates[i].unit) + "/s";
    } else if (entry->first == "p0") {
      label = fmt::format("p{}(0), momentum of {}", i + 1, system.coordinates[i].name);
    } else if (entry->first == "beta_true" || entry->first == "beta_hat0") {
      label = fmt::format("{}{}, {}", system.uncertain[i].name,
                          entry->first == "beta_true" ? " (true)" : "_hat(0)",
                          system.uncertain[i].label);
    } else if (entry->first == "gamma") {
      label = system.prm_info[gamma_index(system, i)].name;
    }
  } else {
    for (int i = 0; i < system.n_prm; ++i)
      if (axis.name == system.prm_info[i].name) {
        label = fmt::format("{}, {}", axis.name, system.prm_info[i].label);
        unit = system.prm_info[i].unit;
      }
  }
  nlohmann::json j{
      {"name", axis.name}, {"kind", axis_kind_name(axis.kind)}, {"label", label}, {"unit", unit}};
  if (!axis.sampled()) {
    j["size"] = axis.size();
    j["first"] = round_trip_text(axis.value(0));
    j["last"] = round_trip_text(axis.value(axis.size() - 1));
  }
  return j;
}

// H_d at p = M(q) q_dot0 of the base setup (V_d when q_dot0 = 0) over the
// plane of the first two product axes, when both are entries of q0: the
// certified set {H_d < c} drawn on the basin figures.
nlohmann::json certificate_map(const SweepContext& context) {
  const SweepPlan& plan = context.plan();
  std::vector<std::size_t> plane;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (!plan.axes[a].sampled() && plan.axes[a].size() >= 2) plane.push_back(a);
  if (plane.size() < 2 || !context.certificate().available) return nullptr;
  int coordinate[2];
  for (int k = 0; k < 2; ++k) {
    const auto entry = vector_entry(plan.axes[plane[k]].name);
    if (!entry || entry->first != "q0") return nullptr;
    coordinate[k] = entry->second;
  }
  const idapbc_system& system = context.system();
  RunSetup setup = context.base();
  setup.prm = context.certificate().prm;
  nlohmann::json values = nlohmann::json::array();
  const Axis &x = plan.axes[plane[0]], &y = plan.axes[plane[1]];
  const double x0 = x.value(0), x1 = x.value(x.size() - 1);
  const double y0 = y.value(0), y1 = y.value(y.size() - 1);
  for (int j = 0; j < kMapPoints; ++j)
    for (int i = 0; i < kMapPoints; ++i) {
      setup.q0[coordinate[0]] = x0 + (x1 - x0) * i / (kMapPoints - 1);
      setup.q0[coordinate[1]] = y0 + (y1 - y0) * j / (kMapPoints - 1);
      values.push_back(round_trip_text(initial_energy(system, setup)));
    }
  return {{"x_axis", plane[0]},      {"y_axis", plane[1]},      {"points", kMapPoints},
          {"x", {round_trip_text(x0), round_trip_text(x1)}}, {"y", {round_trip_text(y0), round_trip_text(y1)}}, {"H_d", values}};
}

}  // namespace

nlohmann::json sweep_meta(const SweepContext& context) {
  const idapbc_system& system = context.system();
  nlohmann::json axes = nlohmann::json::array();
  for (const Axis& axis : context.plan().axes) axes.push_back(axis_json(system, axis));
  nlohmann::json coordinates = nlohmann::json::array(), inputs = nlohmann::json::array();
  for (int i = 0; i < system.n; ++i) coordinates.push_back(named(system.coordinates[i]));
  for (int j = 0; j < system.m; ++j) inputs.push_back(named(system.inputs[j]));
  nlohmann::json controllers = nlohmann::json::array();
  for (const SweepController& c : context.plan().controllers)
    controllers.push_back(sweep_controller_name(c));
  return {{"format", kFormat},
          {"plan_hash", plan_hash(system, context.plan())},
          {"plan", plan_json(system, context.plan())},
          {"system", {{"name", system.name}, {"title", system.title}}},
          {"scenario", {{"name", context.base().scenario}, {"title", context.base().title}}},
          {"runs", context.runs().size()},
          {"columns", context.layout().header()},
          {"axes", axes},
          {"samples", context.plan().samples},
          {"coordinates", coordinates},
          {"inputs", inputs},
          {"controllers", controllers},
          {"tolerance", round_trip_text(context.plan().tolerance)},
          {"certificate", certificate_json(context.certificate())},
          {"certificate_map", certificate_map(context)}};
}

SweepMeta meta_from_json(const nlohmann::json& json) {
  if (json.value("format", "") != kFormat)
    throw UserError("sweep.json is not an idapbc sweep's (format)");
  SweepMeta meta;
  meta.json = json;
  meta.hash = json.at("plan_hash").get<std::string>();
  meta.runs = json.at("runs").get<std::size_t>();
  for (const auto& a : json.at("axes")) meta.layout.axes.push_back(a.at("name").get<std::string>());
  meta.layout.samples = json.at("samples").get<int>() > 0;
  for (const auto& q : json.at("coordinates"))
    meta.layout.coordinates.push_back(q.at("name").get<std::string>());
  for (const auto& u : json.at("inputs"))
    meta.layout.inputs.push_back(u.at("name").get<std::string>());
  return meta;
}

SweepMeta read_meta(const fs::path& dir) {
  const fs::path path = dir / "sweep.json";
  std::ifstream in(path);
  if (!in)
    throw UserError(fmt::format("{}: no sweep.json (not a sweep's result folder)", dir.string()));
  try {
    return meta_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("{}: damaged ({})", path.string(), e.what()));
  }
}

bool check_sweep_dir(const fs::path& dir, const std::string& hash) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return false;
  if (!fs::is_directory(dir, ec))
    throw UserError(fmt::format("{} exists and is not a folder", dir.string()));
  if (!fs::exists(dir / "sweep.json", ec)) {
    if (fs::directory_iterator(dir, ec) != fs::directory_iterator())
      throw UserError(fmt::format(
          "{} holds files but no sweep.json: not a sweep's result folder; choose another --out",
          dir.string()));
    return false;
  }
  const SweepMeta meta = read_meta(dir);
  if (meta.hash != hash)
    throw UserError(
        fmt::format("{} holds a different sweep (plan hash {}, this one {}); choose another --out",
                    dir.string(), meta.hash, hash));
  return true;
}

void prepare_sweep_dir(const fs::path& dir, const nlohmann::json& meta) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  if (!fs::exists(dir / "sweep.json")) write_output_file(dir / "sweep.json", meta.dump(1) + "\n");
}

std::string journal_name(const Part& part) {
  return part.count == 1 ? "journal.csv"
                         : fmt::format("journal.part-{}-of-{}.csv", part.index, part.count);
}

std::string runs_name(const Part& shard) {
  return shard.count == 1 ? "runs.csv"
                          : fmt::format("runs.shard-{}-of-{}.csv", shard.index, shard.count);
}

namespace {

bool is_journal(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.rfind("journal", 0) == 0 && path.extension() == ".csv";
}

// The whole lines of `path` that are rows of `layout`, by index.
void read_rows(const fs::path& path, const RecordLayout& layout,
               std::map<std::size_t, std::string>& rows, bool header) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  std::size_t start = 0;
  bool first = true;
  while (true) {
    const std::size_t end = all.find('\n', start);
    if (end == std::string::npos) break;  // a partial last line: its run is redone
    const std::string line = all.substr(start, end - start);
    start = end + 1;
    if (header && first) {
      first = false;
      continue;
    }
    try {
      const RunRecord r = parse_record(layout, line);
      rows.emplace(r.index, line + "\n");
    } catch (const std::invalid_argument&) {
      if (header) throw UserError(fmt::format("{}: not a row: {}", path.string(), line));
    }
  }
}

}  // namespace

std::map<std::size_t, std::string> read_journals(const fs::path& dir, const RecordLayout& layout) {
  std::map<std::size_t, std::string> rows;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && is_journal(entry.path()))
      read_rows(entry.path(), layout, rows, false);
  return rows;
}

void remove_journals(const fs::path& dir) {
  std::error_code ec;
  std::vector<fs::path> journals;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (entry.is_regular_file() && is_journal(entry.path())) journals.push_back(entry.path());
  for (const fs::path& path : journals) fs::remove(path, ec);
}

void remove_journal(const fs::path& dir, const Part& part) {
  std::error_code ec;
  fs::remove(dir / journal_name(part), ec);
}

JournalWriter::JournalWriter(const fs::path& path, bool fresh) : path_(path) {
  if (!fresh) {
    // Cut a partial last line (a killed writer) so that appending starts clean.
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string all = text.str();
    const std::size_t keep = all.rfind('\n') == std::string::npos ? 0 : all.rfind('\n') + 1;
    std::error_code ec;
    if (keep != all.size() && fs::exists(path, ec)) fs::resize_file(path, keep, ec);
  }
  file_ = std::fopen(path.c_str(), fresh ? "wb" : "ab");
  if (!file_)
    throw UserError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
}

JournalWriter::~JournalWriter() {
  if (file_) std::fclose(file_);
}

void JournalWriter::append(const std::string& line) {
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw UserError(fmt::format("cannot write {}: {}", path_.string(), std::strerror(errno)));
}

std::string runs_csv_text(const RecordLayout& layout,
                          const std::map<std::size_t, std::string>& rows) {
  std::string text;
  for (const std::string& column : layout.header()) text += (text.empty() ? "" : ",") + column;
  text += "\n";
  for (const auto& [index, line] : rows) text += line;
  return text;
}

std::map<std::size_t, std::string> read_runs_csv(const fs::path& path, const RecordLayout& layout) {
  std::map<std::size_t, std::string> rows;
  if (!fs::exists(path)) throw UserError(fmt::format("{} does not exist", path.string()));
  read_rows(path, layout, rows, true);
  return rows;
}

}  // namespace idapbc::runtime
