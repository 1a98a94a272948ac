// fsae-golden: runs each source of the golden file (the quick benchmarks, the replay of the
// committed run) and compares every figure it prints against the committed value within its
// tolerance; --update writes the measured values into the file instead (tests/golden/update).
//
//   fsae-golden --bin-dir DIR [--file tests/golden/figures.json] [--only NAME]... [--update]
//               [--all-rows]
// Run from the repository's root (the commands name config/ and tests/golden/run by relative
// path). Exit 0: every figure as committed (or the file updated); 1: a figure moved, is
// missing or is new, or an update was refused; 2: the file or a command's output is unusable.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/golden/golden_figures.hpp"
#include "tests/support/shell_run.hpp"

namespace fsae::golden {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& word) {
  std::string q = "'";
  for (const char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string read_text(const fs::path& p) {
  std::stringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

struct Measured {
  std::vector<std::pair<std::string, Json>> figures;
  double wall_s = 0;
};

// Runs the source's command (blocking; its stderr kept aside for the error message) and
// returns what it printed as figures, its exit code as the figure "exit_code".
Measured measure(const Source& s, const fs::path& bin_dir) {
  std::string line = quoted((bin_dir / s.command[0]).string());
  for (std::size_t i = 1; i < s.command.size(); ++i) line += " " + quoted(s.command[i]);
  const fs::path err =
      fs::temp_directory_path() / ("fsae-golden-" + std::to_string(::getpid()) + ".stderr");
  const auto t0 = std::chrono::steady_clock::now();
  const test::ShellRun r = test::shell_run_blocking(line + " 2>" + quoted(err.string()));
  Measured m;
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string stderr_text = read_text(err);
  fs::remove(err);
  try {
    m.figures = flatten(measured_json(r.output));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(s.name + " (" + line + ", exit " + std::to_string(r.exit_code) +
                                "): " + e.what() + "\nits stderr:\n" + stderr_text);
  }
  m.figures.emplace_back("exit_code", r.exit_code);
  return m;
}

int run(int argc, char** argv) {
  CLI::App app{"fsae-golden: the golden figures against the committed values"};
  std::string file = "tests/golden/figures.json", bin_dir;
  std::vector<std::string> only;
  bool update = false, all_rows = false;
  app.add_option("--bin-dir", bin_dir, "The build's bin/ (the benchmarks and fsae-replay)")
      ->required();
  app.add_option("--file", file, "The golden file");
  app.add_option("--only", only, "Only this source (repeatable)");
  app.add_flag("--update", update, "Write the measured values into the file");
  app.add_flag("--all-rows", all_rows, "Print every figure, not only those that failed");
  CLI11_PARSE(app, argc, argv);

  Json doc = Json::parse(read_text(file), nullptr, false);
  if (doc.is_discarded()) {
    std::fprintf(stderr, "fsae-golden: %s is not valid JSON (or is missing)\n", file.c_str());
    return 2;
  }
  const std::vector<Source> sources = parse_sources(doc);
  for (const std::string& o : only) {
    if (std::none_of(sources.begin(), sources.end(), [&](const Source& s) { return s.name == o; }))
      throw std::invalid_argument("--only " + o + ": no such source in " + file);
  }
  bool failed = false;
  for (const Source& s : sources) {
    if (!only.empty() && std::find(only.begin(), only.end(), s.name) == only.end()) continue;
    const Measured m = measure(s, bin_dir);
    if (update) {
      const UpdateResult u = update_source(doc, s.name, m.figures);
      std::printf("golden %s: %zu figures %s\n", s.name.c_str(), u.changes.size(),
                  u.refused.empty() ? "changed" : "would change, but the update is refused:");
      for (const std::string& c : u.changes) std::printf("  %s\n", c.c_str());
      for (const std::string& r : u.refused) std::printf("  REFUSED: %s\n", r.c_str());
      failed = failed || !u.refused.empty();
      continue;
    }
    const std::vector<Row> rows = compare(s, m.figures);
    const bool ok = all_ok(rows);
    const auto differ = static_cast<std::size_t>(std::count_if(
        rows.begin(), rows.end(), [](const Row& r) { return r.verdict != Verdict::ok; }));
    if (ok) {
      std::printf("golden %s: %zu figures as committed (ran %.2f s)\n", s.name.c_str(),
                  s.figures.size(), m.wall_s);
    } else {
      std::printf("golden %s: %zu of %zu figures DIFFER (ran %.2f s)\n", s.name.c_str(), differ,
                  rows.size(), m.wall_s);
    }
    if (!ok || all_rows) std::printf("%s", format_table(rows, !all_rows).c_str());
    failed = failed || !ok;
  }
  if (update && failed) {
    std::printf("%s not written: a pinned figure moved\n", file.c_str());
  } else if (update) {
    std::ofstream(file) << doc.dump(2) << "\n";
    std::printf(
        "wrote %s: commit it with the change that moved the figures, and say why in "
        "the message\n",
        file.c_str());
  } else if (failed) {
    std::printf(
        "\nA figure differs from %s. If the change that moved it is meant, run "
        "tests/golden/update (it writes the measured values) and commit the file in the same "
        "commit, with the reason in the message (tests/golden/README.md). If not, the change "
        "broke a figure.\n",
        file.c_str());
  }
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace fsae::golden

int main(int argc, char** argv) {
  try {
    return fsae::golden::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-golden: %s\n", e.what());
    return 2;
  }
}
