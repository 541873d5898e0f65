#include "sweep_record.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "metrics.hpp"

namespace idapbc::runtime {

namespace {

void put(std::string& line, double x) {
  if (!line.empty()) line += ',';
  if (!std::isnan(x)) line += fmt::format("{}", x);
}

void put(std::string& line, const std::string& text) {
  if (!line.empty()) line += ',';
  line += text;
}

// A reason quoted for CSV: quotes doubled, line breaks as spaces.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"')
      out += "\"\"";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out + "\"";
}

// The fields of a line: comma-separated, the last one possibly quoted.
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        field += c;
      }
    } else if (c == '"' && field.empty()) {
      in_quotes = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  if (in_quotes) throw std::invalid_argument("unterminated quote");
  fields.push_back(field);
  return fields;
}

double number(const std::string& field) {
  if (field.empty()) return kNaN;
  char* end = nullptr;
  const double x = std::strtod(field.c_str(), &end);
  if (end != field.c_str() + field.size()) throw std::invalid_argument("bad number " + field);
  return x;
}

long integer(const std::string& field) {
  char* end = nullptr;
  const long x = std::strtol(field.c_str(), &end, 10);
  if (field.empty() || end != field.c_str() + field.size())
    throw std::invalid_argument("bad integer " + field);
  return x;
}

}  // namespace

std::vector<std::string> RecordLayout::header() const {
  std::vector<std::string> h{"run", "controller"};
  h.insert(h.end(), axes.begin(), axes.end());
  if (samples) h.emplace_back("sample");
  for (const char* c : {"outcome", "t_outcome", "settling_time"}) h.emplace_back(c);
  for (const std::string& q : coordinates) h.push_back("settling_" + q);
  h.emplace_back("final_error");
  for (const std::string& u : inputs) h.push_back("peak_abs_" + u);
  for (const std::string& u : inputs) h.push_back("integral_square_" + u);
  for (const char* c : {"max_dHd_star_dt", "H_d0", "in_certified", "reason"}) h.emplace_back(c);
  return h;
}

std::string format_record(const RecordLayout& layout, const RunRecord& r) {
  std::string line = std::to_string(r.index);
  put(line, r.controller);
  for (double x : r.values) put(line, x);
  if (layout.samples) put(line, std::to_string(r.sample));
  put(line, std::string(outcome_name(r.outcome)));
  put(line, r.t_outcome);
  put(line, r.settling_time);
  for (std::size_t i = 0; i < layout.coordinates.size(); ++i)
    put(line, i < r.settling.size() ? r.settling[i] : kNaN);
  put(line, r.final_error);
  for (std::size_t j = 0; j < layout.inputs.size(); ++j)
    put(line, j < r.peak_abs_u.size() ? r.peak_abs_u[j] : kNaN);
  for (std::size_t j = 0; j < layout.inputs.size(); ++j)
    put(line, j < r.integral_square_u.size() ? r.integral_square_u[j] : kNaN);
  put(line, r.max_dHd_star_dt);
  put(line, r.H_d0);
  put(line, r.in_certified < 0 ? std::string() : std::to_string(r.in_certified));
  put(line, r.reason.empty() ? std::string() : quoted(r.reason));
  return line + "\n";
}

RunRecord parse_record(const RecordLayout& layout, const std::string& line) {
  const std::vector<std::string> f = split(line);
  if (f.size() != layout.header().size())
    throw std::invalid_argument(
        fmt::format("{} fields, expected {}", f.size(), layout.header().size()));
  RunRecord r;
  std::size_t at = 0;
  const long index = integer(f[at++]);
  if (index < 0) throw std::invalid_argument("negative run index");
  r.index = static_cast<std::size_t>(index);
  r.controller = f[at++];
  for (std::size_t a = 0; a < layout.axes.size(); ++a) r.values.push_back(number(f[at++]));
  if (layout.samples) r.sample = static_cast<int>(integer(f[at++]));
  const auto outcome = parse_outcome(f[at++]);
  if (!outcome) throw std::invalid_argument("unknown outcome");
  r.outcome = *outcome;
  r.t_outcome = number(f[at++]);
  r.settling_time = number(f[at++]);
  for (std::size_t i = 0; i < layout.coordinates.size(); ++i) r.settling.push_back(number(f[at++]));
  r.final_error = number(f[at++]);
  for (std::size_t j = 0; j < layout.inputs.size(); ++j) r.peak_abs_u.push_back(number(f[at++]));
  for (std::size_t j = 0; j < layout.inputs.size(); ++j)
    r.integral_square_u.push_back(number(f[at++]));
  r.max_dHd_star_dt = number(f[at++]);
  r.H_d0 = number(f[at++]);
  r.in_certified = f[at].empty() ? -1 : static_cast<int>(integer(f[at]));
  ++at;
  r.reason = f[at];
  return r;
}

}  // namespace idapbc::runtime
