#include "sim/tools/racing_inputs.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "control/trajectory/grip_speed.hpp"

namespace fsae::sim::tools {

control::racing::CarLimits car_limits_from(const VehicleParams& v) {
  return control::trajectory::car_limits(v, v.wheelbase_m);
}

control::racing::TrackInput track_input_from(const Track& track) {
  control::racing::TrackInput t;
  t.closed = track.closed();
  for (const auto& p : track.points())
    t.points.push_back({p.east_m, p.north_m, p.left_m, p.right_m});
  return t;
}

std::filesystem::path resolve_scenario(const std::string& track,
                                       const std::filesystem::path& scenarios_dir) {
  namespace fs = std::filesystem;
  if (track.empty()) throw std::invalid_argument("TRACK is empty: give a scenario file or name");
  if (fs::is_regular_file(track)) return track;
  const fs::path named = scenarios_dir / (track + ".toml");
  if (track.find('/') == std::string::npos && fs::is_regular_file(named)) return named;
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scenarios_dir, ec)) {
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("no scenario '" + track + "': not a file, and not a name in " +
                              scenarios_dir.string() + " (" +
                              (known.empty() ? "none found there" : "known: " + known) + ")");
}

}  // namespace fsae::sim::tools
