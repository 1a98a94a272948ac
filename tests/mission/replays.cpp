#include "tests/mission/replays.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/safety/processes.hpp"

namespace fsae::mission {
namespace fs = std::filesystem;

std::vector<ReplayFigures> replay_runs(const std::string& replay_bin, const fs::path& control_runs,
                                       const fs::path& log_dir) {
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(control_runs, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "cycles.bin")) dirs.push_back(e.path());
  }
  std::sort(dirs.begin(), dirs.end());  // named <stamp>-<pid>: oldest first
  std::vector<ReplayFigures> out;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    ReplayFigures f;
    f.run_dir = dirs[i].string();
    const std::string log = (log_dir / ("replay-" + std::to_string(i + 1) + ".json")).string();
    std::error_code rm;
    fs::remove(log, rm);
    safety::test::Child c = safety::test::spawn({replay_bin, "--json", f.run_dir}, log);
    const int rc = c.wait_exit();
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    try {
      const nlohmann::json j = nlohmann::json::parse(text.str());
      f.identical = j.at("identical").get<bool>() && rc == 0;
      f.cycles = j.at("cycles").get<double>();
      f.matched = j.at("matched").get<double>();
      f.speedup = j.at("speedup").get<double>();
      f.run_s = j.at("run_s").get<double>();
      f.summary_present = j.value("summary_present", false);
      if (!f.identical) f.error = j.dump();
    } catch (const std::exception&) {
      f.error = "fsae-replay exit " + std::to_string(rc) + ": " + text.str().substr(0, 300);
    }
    if (std::ifstream s(dirs[i] / "summary.json"); s) {
      try {
        const nlohmann::json j = nlohmann::json::parse(s);
        if (j.contains("run") && j["run"].contains("mb_per_min")) {
          f.mb_per_min = j["run"]["mb_per_min"].get<double>();
        }
      } catch (const std::exception&) {
      }
    }
    if (f.mb_per_min == 0 && f.run_s > 0) {  // killed: no summary, so from the files on disk
      std::uintmax_t bytes = 0;
      for (const auto& e : fs::recursive_directory_iterator(dirs[i], ec)) {
        if (e.is_regular_file(ec)) bytes += e.file_size(ec);
      }
      f.mb_per_min = static_cast<double>(bytes) / 1e6 / (f.run_s / 60.0);
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace fsae::mission
