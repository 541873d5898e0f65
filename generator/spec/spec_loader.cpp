#include "spec/spec_loader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>

#include "spec/input_limits.hpp"
#include "spec/loader_steps.hpp"
#include "spec/toml_guard.hpp"

namespace idapbc {

namespace {

/// `name` with control characters written as escapes (a newline as \n), so
/// that an error quoting a hostile name stays on one line.
std::string printable(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (byte < 0x20 || byte == 0x7f) out += "\\x" + std::string(1, "0123456789abcdef"[byte >> 4]) + "0123456789abcdef"[byte & 15];
    else out += c;
  }
  return out;
}

}  // namespace

void claim_name(LoadContext& ctx, const toml::node& node, const std::string& name,
                const std::string& owner, NameUse use) {
  claim_name_at(ctx, loc_of(ctx.spec, node), name, owner, use);
}

void claim_name_at(LoadContext& ctx, const SourceLoc& at, const std::string& name,
                   const std::string& owner, NameUse use) {
  if (const std::string problem = name_problem(name, use); !problem.empty())
    ctx.spec.fail(at, "invalid name '" + printable(name) + "' for " + owner + ": " + problem);
  if (const auto previous = ctx.names.claim(name, owner))
    ctx.spec.fail(at, "name '" + name + "' of " + owner + " is already used by " + *previous);
}

const toml::table* section(const LoadContext& ctx, const std::string& key, bool required) {
  const toml::node* node = ctx.top.find(key);
  if (!node) {
    if (required) ctx.spec.fail({ctx.spec.path, 0, 0}, "missing section [" + key + "]");
    return nullptr;
  }
  if (const auto* table = node->as_table()) return table;
  ctx.spec.fail(loc_of(ctx.spec, *node), "'" + key + "' must be a table ([" + key + "])");
}

std::vector<const toml::table*> table_array(const LoadContext& ctx, const std::string& key,
                                            bool required) {
  std::vector<const toml::table*> tables;
  const toml::node* node = ctx.top.find(key);
  if (node) {
    const std::string type_error = "'" + key + "' must be an array of tables ([[" + key + "]])";
    const auto* array = node->as_array();
    if (!array) ctx.spec.fail(loc_of(ctx.spec, *node), type_error);
    for (const auto& item : *array) {
      if (!item.is_table()) ctx.spec.fail(loc_of(ctx.spec, item), type_error);
      tables.push_back(item.as_table());
    }
  }
  if (tables.empty() && required)
    ctx.spec.fail({ctx.spec.path, 0, 0}, "missing section [[" + key + "]]");
  return tables;
}

Spec load_spec_text(const std::string& text, const std::string& path) {
  Spec spec;
  spec.path = path;
  spec.text = text;

  if (text.size() > limits::kSpecBytes)
    spec.fail({path, 0, 0}, fmt::format("the spec is {} bytes long; the limit is {} bytes (1 MiB)",
                                        text.size(), limits::kSpecBytes));
  // toml++ 3.3 has undefined behaviour on some non-ASCII input (toml_guard.hpp).
  if (const auto problem = toml_text_problem(text)) {
    const std::size_t at = problem->offset;
    const std::size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
    const std::size_t column = newline == std::string::npos ? at + 1 : at - newline;
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
    spec.fail({path, static_cast<int>(line), static_cast<int>(column)}, problem->what);
  }

  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(path));
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    std::string description(e.description());
    if (!description.empty()) description[0] = static_cast<char>(std::tolower(description[0]));
    spec.fail({path, static_cast<int>(begin.line), static_cast<int>(begin.column)},
              "invalid TOML: " + description);
  }

  const TableReader top(spec, root, "",
                        {"name", "title", "description", "momenta", "coordinates", "parameters",
                         "gains", "design_constants", "inputs", "definitions", "model",
                         "design", "uncertainty", "scenarios"});
  LoadContext ctx{spec, top, {}, {}};
  load_declarations(ctx);
  load_definitions(ctx);
  load_equations(ctx);
  load_scenarios(ctx);
  return spec;
}

namespace {

const char* file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// The text of the spec file at `path`: a regular file of at most
/// kMaxSpecBytes. O_NONBLOCK so that opening a FIFO cannot block; the type is
/// checked on the opened descriptor, so the file read is the file checked.
std::string read_spec_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw InputError({path, 0, 0}, std::string("cannot open the spec file: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    throw InputError({path, 0, 0}, std::string("cannot read the spec file: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw InputError({path, 0, 0},
                     std::string("the spec must be a regular file, this is ") + file_kind(st.st_mode));
  const auto too_big = [&](std::size_t bytes) {
    return InputError({path, 0, 0}, "the spec file has " + std::to_string(bytes) +
                                        " bytes; a spec may have at most " +
                                        std::to_string(kMaxSpecBytes) + " (1 MiB)");
  };
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxSpecBytes)
    throw too_big(static_cast<std::size_t>(st.st_size));
  // Read at most one byte past the limit: a file that grows while read is
  // still bounded.
  std::string text(kMaxSpecBytes + 1, '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t r = ::read(fd, text.data() + got, text.size() - got);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0)
      throw InputError({path, 0, 0}, std::string("cannot read the spec file: ") + std::strerror(errno));
    if (r == 0) break;
    got += static_cast<std::size_t>(r);
  }
  if (got > kMaxSpecBytes) throw too_big(got);
  text.resize(got);
  return text;
}

}  // namespace

Spec load_spec(const std::string& path) { return load_spec_text(read_spec_file(path), path); }

}  // namespace idapbc
