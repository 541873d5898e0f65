#include "cli/commands.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <sstream>

#include "check/report_format.hpp"
#include "codegen/generate.hpp"
#include "emit/atomic_files.hpp"
#include "emit/unified_diff.hpp"
#include "spec/spec_loader.hpp"

namespace idapbc::cli {

namespace {

Target parse_target(const std::string& t) {
  if (t == "cpp") return Target::Cpp;
  if (t == "c") return Target::C;
  throw InputError({}, "--target must be 'cpp' or 'c', got '" + t + "'");
}

std::string default_dir(const Spec& spec, Target target) {
  const std::string base = "generated/" + spec.name;
  return target == Target::C ? base + "/c" : base;
}

Derivation parse_derivation(const std::string& d) {
  if (d == "auto") return Derivation::Auto;
  if (d == "symbolic") return Derivation::Symbolic;
  if (d == "structured") return Derivation::Structured;
  throw InputError({}, "--derivation must be 'auto', 'symbolic' or 'structured', got '" + d + "'");
}

/// One status line on stderr, rewritten per stage, when stdout is a
/// terminal (a person is waiting); silent when piped or redirected.
class StageProgress {
 public:
  StageProgress() : shown_(::isatty(STDOUT_FILENO) && ::isatty(STDERR_FILENO)) {}
  ~StageProgress() {
    if (shown_ && stages_ > 0) std::cerr << "\r\033[K" << std::flush;
  }
  StageProgress(const StageProgress&) = delete;
  StageProgress& operator=(const StageProgress&) = delete;

  std::function<void(const std::string&)> callback() {
    if (!shown_) return {};
    return [this](const std::string& stage) {
      ++stages_;
      std::cerr << fmt::format("\r\033[Kidapbc check: [{}] {} ...", stages_, stage) << std::flush;
    };
  }

 private:
  bool shown_;
  int stages_ = 0;
};

Verification verify_with_progress(const Spec& spec, const std::string& derivation) {
  StageProgress progress;
  CheckOptions options;
  options.derivation = parse_derivation(derivation);
  options.on_stage = progress.callback();
  return verify(spec, options);
}

struct Generation {
  std::string dir;
  std::vector<GeneratedFile> files;
  bool verified = true;  ///< false: a check failed, `files` is empty
};

/// Loads, verifies and renders; the check report goes to stderr on failure.
Generation render_all(const GenerateArgs& args) {
  const Spec spec = load_spec(args.spec);
  const Target target = parse_target(args.target);
  if (args.precision != "double" && args.precision != "float")
    throw InputError({}, "--precision must be 'double' or 'float', got '" + args.precision + "'");
  const Precision precision = args.precision == "float" ? Precision::Float : Precision::Double;
  if (precision == Precision::Float && target != Target::C)
    throw InputError({}, "--precision float is for the C target (add --target c); the C++ target is double");
  const Verification v = verify_with_progress(spec, args.derivation);
  Generation g;
  if (!v.report.passed() || !v.design_derived) {
    // A design that does not verify is a failed check (exit 1), not bad input.
    std::cerr << format_report_text(v.report)
              << spec.path << ": error: the design does not verify; nothing was generated\n";
    g.verified = false;
    return g;
  }
  g.files = generate_files(spec, v, {target, !args.no_cse, precision});
  g.dir = args.out_dir.empty() ? default_dir(spec, target) : args.out_dir;
  return g;
}

std::string read_file_or_empty(const std::filesystem::path& path, bool& exists) {
  std::ifstream in(path, std::ios::binary);
  exists = static_cast<bool>(in);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int check(const CheckArgs& args) {
  const Spec spec = load_spec(args.spec);
  const Verification v = verify_with_progress(spec, args.derivation);
  if (args.json) {
    std::cout << format_report_json(v.report);
  } else {
    std::cout << format_report_text(v.report);
    if (args.show || args.latex) std::cout << "\n" << format_shown(v.report, args.latex);
  }
  return v.report.passed() ? 0 : 1;
}

int generate(const GenerateArgs& args) {
  const Generation g = render_all(args);
  if (!g.verified) return 1;
  std::vector<std::pair<std::string, std::string>> files;
  for (const GeneratedFile& f : g.files) files.emplace_back(f.name, f.text);
  write_files_atomically(g.dir, files);
  for (const GeneratedFile& f : g.files)
    std::cout << (std::filesystem::path(g.dir) / f.name).string() << "\n";
  return 0;
}

int diff(const GenerateArgs& args) {
  const Generation g = render_all(args);
  if (!g.verified) return 1;
  bool same = true;
  for (const GeneratedFile& f : g.files) {
    const std::filesystem::path path = std::filesystem::path(g.dir) / f.name;
    bool exists = false;
    const std::string old_text = read_file_or_empty(path, exists);
    const std::string d = unified_diff(exists ? path.string() : "/dev/null", old_text,
                                       path.string() + " (generated)", f.text);
    if (!d.empty()) {
      same = false;
      std::cout << d;
    }
  }
  return same ? 0 : 1;
}

}  // namespace idapbc::cli
