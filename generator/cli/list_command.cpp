#include "cli/list_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <vector>

#include "spec/diagnostics.hpp"
#include "spec/spec_loader.hpp"

namespace idapbc::cli {

namespace {

struct Row {
  std::string name, title, n, m, k, description;
};

/// `line` without trailing blanks (an empty last column leaves them).
std::string trimmed(std::string line) {
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

}  // namespace

CLI::App* add_list_command(CLI::App& app, ListArgs& args) {
  CLI::App* cmd = app.add_subcommand("list", "Show the system specs of a directory, one line each");
  cmd->add_option("--dir", args.dir, "Directory of system specs (default systems)");
  return cmd;
}

int list(const ListArgs& args) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(args.dir, ec)) {
    std::cerr << args.dir << ": error: not a directory\n";
    return 2;
  }
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(args.dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".toml") files.push_back(entry.path());
  if (ec) {
    std::cerr << args.dir << ": error: cannot read the directory: " << ec.message() << "\n";
    return 2;
  }
  // Loading order is fixed so that the errors come out in a stable order.
  std::sort(files.begin(), files.end());

  std::vector<Row> rows;
  bool all_loaded = true;
  for (const fs::path& file : files) {
    try {
      const Spec spec = load_spec(file.string());
      rows.push_back({spec.name, spec.title, std::to_string(spec.n()), std::to_string(spec.m()),
                      std::to_string(spec.k()), spec.description});
    } catch (const InputError& e) {
      std::cerr << e.what() << "\n";
      all_loaded = false;
    }
  }
  if (files.empty()) std::cerr << "no system specs (*.toml) in " << args.dir << "\n";
  if (rows.empty()) return all_loaded ? 0 : 2;

  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.name < b.name; });
  const Row header{"name", "title", "n", "m", "k", "description"};
  std::size_t name_w = header.name.size(), title_w = header.title.size(), size_w = 1;
  for (const Row& r : rows) {
    name_w = std::max(name_w, r.name.size());
    title_w = std::max(title_w, r.title.size());
    size_w = std::max({size_w, r.n.size(), r.m.size(), r.k.size()});
  }
  const auto print = [&](const Row& r) {
    std::cout << trimmed(fmt::format("{:<{}}  {:<{}}  {:>{}} {:>{}} {:>{}}  {}", r.name, name_w,
                                     r.title, title_w, r.n, size_w, r.m, size_w, r.k, size_w,
                                     r.description))
              << "\n";
  };
  print(header);
  for (const Row& r : rows) print(r);
  return all_loaded ? 0 : 2;
}

}  // namespace idapbc::cli
