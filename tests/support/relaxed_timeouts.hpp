#pragma once
// The whole-car tests' relaxed timeouts, from their one source, tests/support/relaxed_timeouts.json
// (why they are relaxed is written there; operator/web/e2e/rig.mjs reads the same file). Read
// from the repository's root, where every whole-car test runs (they open config/scenarios so).

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsae::test {

inline constexpr const char* kRelaxedTimeoutsFile = "tests/support/relaxed_timeouts.json";

// The program's "KEY=VALUE" settings (e.g. "fsae-watchdog", "fsae-sim"), one per --set. Throws
// std::runtime_error naming the file for a missing or malformed file or an unknown program.
inline std::vector<std::string> relaxed_timeout_sets(
    const std::string& program, const std::filesystem::path& file = kRelaxedTimeoutsFile) {
  std::ifstream in(file);
  if (!in) {
    throw std::runtime_error(file.string() + ": cannot open (run from the repository's root; cwd " +
                             std::filesystem::current_path().string() + ")");
  }
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    throw std::runtime_error(file.string() + ": not a JSON object");
  }
  if (!j.contains(program) || !j[program].is_object()) {
    throw std::runtime_error(file.string() + ": no table for program '" + program + "'");
  }
  std::vector<std::string> sets;
  for (const auto& [key, value] : j[program].items()) {
    if (!value.is_number()) {
      throw std::runtime_error(file.string() + ": " + program + "." + key + " is not a number");
    }
    sets.push_back(key + "=" + value.dump());
  }
  return sets;
}

}  // namespace fsae::test
