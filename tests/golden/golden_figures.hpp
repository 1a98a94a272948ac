#pragma once
// Golden figures (issue 16 item 2): the committed figures of the quick benchmarks and of the
// replay of a committed run, each with its tolerance, compared against what a run measures.
// Pure: the file's JSON and the measured JSON in, rows and a new file out; running the
// commands is golden_main.cpp's.

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace fsae::golden {

using Json = nlohmann::ordered_json;

struct Figure {
  std::string name;      // the measured JSON's key path, nested keys joined with '.'
  Json value;            // number, bool, string or null (a NaN the tool printed)
  double tolerance = 0;  // absolute; 0: exact (the code is deterministic)
  std::string reason;    // why the tolerance (required when it is not 0)
  std::string pinned;    // non-empty: update never rewrites it, this says what to do instead
};

struct Source {
  std::string name;                  // "bench-drive"
  std::vector<std::string> command;  // command[0] is a binary in the build's bin/
  std::string exact_because;         // why exact comparison holds for its figures
  // Measured keys deliberately left out (wall-clock timed ...), each with why.
  std::vector<std::pair<std::string, std::string>> not_compared;
  std::vector<Figure> figures;
};

// The golden file's sources. Throws std::invalid_argument naming the source, figure and what is
// wrong (a missing field, a tolerance < 0, a tolerance without a reason, a tolerance on a
// figure that is not a number, a figure also listed as not compared, a repeated name).
std::vector<Source> parse_sources(const Json& file);

// A measured JSON object as key path -> leaf ("a": {"b": 1} gives "a.b" -> 1); arrays are
// leaves. The command's exit code is added as the figure "exit_code".
std::vector<std::pair<std::string, Json>> flatten(const Json& measured);

enum class Verdict { ok, moved, missing, unexpected };

struct Row {
  std::string figure, committed, measured, tolerance;
  Verdict verdict = Verdict::ok;
};

// One row per committed figure, and one per measured key neither committed nor listed as not
// compared (a new figure must be committed or excluded with its reason).
std::vector<Row> compare(const Source& source,
                         const std::vector<std::pair<std::string, Json>>& measured);

bool all_ok(const std::vector<Row>& rows);

// The table people read on a mismatch: figure, committed, measured, tolerance, verdict; with
// only_failures the rows that passed are left out.
std::string format_table(const std::vector<Row>& rows, bool only_failures);

struct UpdateResult {
  std::vector<std::string> changes;  // "figure: old -> new", "figure: added", "figure: removed"
  std::vector<std::string> refused;  // pinned figures that moved, with what to do instead
};

// Writes the measured values into the source's figures in `file` (tolerances and reasons
// kept), adds new figures as exact, removes figures no longer measured. Pinned figures that
// moved are refused and left as they are.
UpdateResult update_source(Json& file, const std::string& source_name,
                           const std::vector<std::pair<std::string, Json>>& measured);

// The JSON a command printed: its whole output, or else its last line that parses as a JSON
// object (the benchmarks print tables first). Throws std::invalid_argument quoting the tail.
Json measured_json(const std::string& output);

}  // namespace fsae::golden
