#include "check/report_format.hpp"

#include "check/math_text.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>

namespace idapbc {

namespace {

const char* status_word(CheckStatus s) {
  switch (s) {
    case CheckStatus::Pass: return "PASS";
    case CheckStatus::Fail: return "FAIL";
    case CheckStatus::Info: return "INFO";
  }
  return "?";
}

}  // namespace

namespace {

constexpr std::size_t kReportWidth = 100;

/// `text` after `lead` (already `lead.size()` columns), broken at spaces so
/// that no line passes kReportWidth; continuation lines start with `indent`
/// spaces. A word longer than a whole line is cut where the line ends.
std::string wrapped(const std::string& lead, const std::string& text, std::size_t indent) {
  std::string out = lead;
  std::size_t column = lead.size();
  std::size_t at = 0;
  while (at < text.size()) {
    if (column >= kReportWidth - 10) {  // a very long lead: start below it
      out += "\n" + std::string(indent, ' ');
      column = indent;
    }
    const std::size_t room = kReportWidth - column;
    if (text.size() - at <= room) {
      out += text.substr(at);
      break;
    }
    std::size_t cut = text.rfind(' ', at + room);
    if (cut == std::string::npos || cut <= at) cut = at + room;  // no space: a hard cut
    std::string line = text.substr(at, cut - at);
    while (!line.empty() && line.back() == ' ') line.pop_back();  // "a  [m]" cut at its second space
    out += line;
    at = cut;
    while (at < text.size() && text[at] == ' ') ++at;
    out += "\n" + std::string(indent, ' ');
    column = indent;
  }
  return out + "\n";
}

/// "file:line:col: " as a compiler starts an error, so that an editor can
/// jump there; "" for a location without a line.
std::string location_prefix(const SourceLoc& loc) {
  if (loc.line <= 0) return {};
  std::string out = (loc.file.empty() ? std::string("<input>") : loc.file) + ":" +
                    std::to_string(loc.line);
  if (loc.column > 0) out += ":" + std::to_string(loc.column);
  return out + ": ";
}

}  // namespace

std::string format_report_text(const CheckReport& report, bool with_timing) {
  std::string out = wrapped("", fmt::format("{} ({})", report.title, report.spec_path), 2);
  // The figures below use the spec's definitions: say what they stand for.
  std::string definitions;
  for (const auto& [name, text] : report.definitions)
    definitions += fmt::format("{}{} = {}", definitions.empty() ? "" : "; ", name, text);
  if (!definitions.empty()) out += wrapped("where ", definitions, 6);
  if (!report.legend.empty()) out += wrapped("where ", report.legend, 6);
  std::size_t width = 0;
  for (const CheckResult& r : report.results) width = std::max(width, r.title.size());
  int pass = 0, fail = 0, info = 0;
  for (const CheckResult& r : report.results) {
    (r.status == CheckStatus::Pass ? pass : r.status == CheckStatus::Fail ? fail : info)++;
    // Lines stay within 100 columns (check_report.txt is a generated file
    // too): the figure and method wrap under the status word.
    std::string text = r.figure;
    if (!r.method.empty()) text += fmt::format("  [{}]", r.method);
    // A FAIL line starts with where the field to change is written, as a
    // compiler's error does; the other fields it concerns follow as notes.
    const bool located = r.status == CheckStatus::Fail && !r.locations.empty();
    const std::string where = located ? location_prefix(r.locations.front().loc) : "";
    // (Its title is not padded: the location has moved it out of the column.)
    out += wrapped(fmt::format("{}{}  {:<{}}  ", where, status_word(r.status), r.title,
                               located ? 0 : width),
                   text, 6);
    for (const std::string& d : r.details) out += wrapped("      ", d, 8);
    if (located)
      for (std::size_t i = 1; i < r.locations.size(); ++i)
        out += wrapped(location_prefix(r.locations[i].loc),
                       fmt::format("note: {} also depends on {}", r.title, r.locations[i].field),
                       8);
  }
  out += fmt::format("{} checks: {} passed, {} failed, {} info", report.results.size(), pass,
                     fail, info);
  out += with_timing ? fmt::format(" ({:.3f} s)\n", report.seconds) : std::string("\n");
  return out;
}

std::string format_report_json(const CheckReport& report) {
  nlohmann::ordered_json j;
  j["system"] = report.system;
  j["title"] = report.title;
  j["spec"] = report.spec_path;
  j["passed"] = report.passed();
  j["seconds"] = report.seconds;
  j["legend"] = report.legend;
  j["definitions"] = nlohmann::ordered_json::object();
  for (const auto& [name, text] : report.definitions) j["definitions"][name] = text;
  j["checks"] = nlohmann::ordered_json::array();
  for (const CheckResult& r : report.results) {
    nlohmann::ordered_json c;
    c["id"] = r.id;
    c["title"] = r.title;
    c["status"] = status_word(r.status);
    c["figure"] = r.figure;
    c["method"] = r.method;
    c["details"] = r.details;
    // Every field the check concerns, the one to change first first.
    c["locations"] = nlohmann::ordered_json::array();
    for (const FieldLocation& f : r.locations)
      c["locations"].push_back(
          {{"field", f.field}, {"file", f.loc.file}, {"line", f.loc.line}, {"column", f.loc.column}});
    j["checks"].push_back(c);
  }
  nlohmann::ordered_json shown = nlohmann::ordered_json::object();
  for (const ShownExpression& s : report.shown) {
    shown[s.name] = math_text(s.value);
  }
  j["derived"] = shown;
  return j.dump(2) + "\n";
}

namespace {

/// "name = text" broken into lines of at most kReportWidth columns, the
/// further ones indented by 4: each break is before a ' + ' or ' - ' of the
/// least parenthesis depth that fits (the terms of the outermost sum first),
/// else before any such operator, else at a ', '. A term too long for any
/// line stays whole.
std::string wrapped_equation(const std::string& name, const std::string& text) {
  constexpr std::size_t kIndent = 4;
  struct Break {
    std::size_t at;  ///< the space before the operator (or after the comma)
    int depth;
  };
  std::vector<Break> breaks;
  int depth = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '(' || c == '[') ++depth;
    if (c == ')' || c == ']') --depth;
    if (c == ' ' && i + 2 < text.size() && (text[i + 1] == '+' || text[i + 1] == '-') &&
        text[i + 2] == ' ')
      breaks.push_back({i, depth});
    if (c == ',' && i + 1 < text.size() && text[i + 1] == ' ') breaks.push_back({i + 1, depth + 1});
  }
  std::string out = name + " = ";
  std::size_t column = out.size(), at = 0;
  while (text.size() - at > kReportWidth - column) {
    const std::size_t limit = at + (kReportWidth - column);  // the last character that fits
    // Among the breaks that fit, the shallowest; among those, the last.
    const Break* best = nullptr;
    for (const Break& b : breaks)
      if (b.at > at && b.at <= limit && (!best || b.depth <= best->depth)) best = &b;
    if (!best)  // nothing fits: the first break after the limit
      for (const Break& b : breaks)
        if (b.at > at) {
          best = &b;
          break;
        }
    if (!best) break;
    out += text.substr(at, best->at - at) + "\n" + std::string(kIndent, ' ');
    column = kIndent;
    at = best->at + 1;  // the operator starts the next line
  }
  return out + text.substr(at) + "\n";
}

}  // namespace

std::string format_shown(const CheckReport& report, bool latex) {
  std::ostringstream out;
  if (!report.legend.empty()) out << wrapped("where ", report.legend, 6);
  for (const ShownExpression& s : report.shown) {
    if (latex)
      out << s.name << ": $" << GiNaC::latex << s.value << GiNaC::dflt << "$\n";
    else
      out << wrapped_equation(s.name, math_text(s.value));
  }
  return out.str();
}

}  // namespace idapbc
