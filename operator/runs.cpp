#include "operator/runs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "car/run/run_files.hpp"

namespace fsae::op {
namespace fs = std::filesystem;

bool valid_run_id(const std::string& id) {
  if (id.empty() || id.size() > 128 || id == "." || id == "..") return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

nlohmann::ordered_json list_runs_blocking(const fs::path& root) {
  std::vector<fs::path> dirs;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec)) {
    if (e.is_directory() && fs::exists(e.path() / "cycles.bin")) dirs.push_back(e.path());
  }
  std::sort(dirs.begin(), dirs.end(), std::greater<>());
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const fs::path& d : dirs) {
    nlohmann::ordered_json r = {{"id", d.filename().string()},
                                {"started", d.filename().string().substr(0, 15)}};
    try {
      const car::CycleLog log = car::read_cycle_log(d / "cycles.bin");
      r["cycles"] = log.cycles.size();
      r["seconds"] =
          log.cycles.empty()
              ? 0.0
              : static_cast<double>(log.cycles.back().release_ns - log.cycles.front().release_ns) *
                    1e-9;
    } catch (const std::exception& e) {
      r["cycles"] = 0;
      r["seconds"] = 0.0;
      r["error"] = e.what();
    }
    r["killed"] = !fs::exists(d / "summary.json");
    out.push_back(r);
  }
  return out;
}

nlohmann::ordered_json run_series_blocking(const fs::path& run_dir, std::size_t every) {
  const car::CycleLog log = car::read_cycle_log(run_dir / "cycles.bin");
  nlohmann::ordered_json t = nlohmann::ordered_json::array(), e = t, n = t, v = t, xt = t, he = t,
                         st = t, th = t, br = t, cu = t, wl = t;
  // JSON has no NaN: a cycle that followed no route is a null, which the plots leave as a gap.
  const auto finite_or_null = [](double x) {
    return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
  };
  const std::int64_t t0 = log.cycles.empty() ? 0 : log.cycles.front().release_ns;
  for (std::size_t i = 0; i < log.cycles.size(); i += every) {
    const msg::CycleRecord& c = log.cycles[i];
    t.push_back(static_cast<double>(c.release_ns - t0) * 1e-9);
    e.push_back(c.east_m);
    n.push_back(c.north_m);
    v.push_back(c.speed_mps);
    xt.push_back(finite_or_null(c.cross_track_m));
    he.push_back(finite_or_null(c.heading_error_rad));
    // Normalised from the firmware's units (msg/actuator_command.hpp) like the live state.
    const double steer = c.command.steer_cmd;
    st.push_back(steer >= 0 ? steer / 127.0 : steer / 128.0);
    th.push_back(c.command.throttle_cmd / 255.0);
    br.push_back(c.command.brake_cmd / 255.0);
    cu.push_back(static_cast<double>(c.compute_ns) * 1e-3);
    wl.push_back(static_cast<double>(c.wake_ns - c.release_ns) * 1e-3);
  }
  return {{"t_s", t},         {"east_m", e},          {"north_m", n},
          {"speed_mps", v},   {"cross_track_m", xt},  {"heading_error_rad", he},
          {"steering", st},   {"throttle", th},       {"brake", br},
          {"compute_us", cu}, {"wake_latency_us", wl}};
}

namespace {

// One ustar header block (POSIX.1-1988): name, mode, sizes in octal, checksum over the block.
void tar_header(std::string& out, const std::string& name, std::uintmax_t size) {
  char h[512] = {};
  std::snprintf(h, 100, "%s", name.c_str());
  std::snprintf(h + 100, 8, "%07o", 0644);
  std::snprintf(h + 108, 8, "%07o", 0);
  std::snprintf(h + 116, 8, "%07o", 0);
  std::snprintf(h + 124, 12, "%011llo", static_cast<unsigned long long>(size));
  std::snprintf(h + 136, 12, "%011o", 0);
  std::memset(h + 148, ' ', 8);
  h[156] = '0';
  std::memcpy(h + 257, "ustar", 6);
  std::memcpy(h + 263, "00", 2);
  unsigned sum = 0;
  for (const char c : h) sum += static_cast<unsigned char>(c);
  std::snprintf(h + 148, 8, "%06o", sum);
  out.append(h, sizeof h);
}

}  // namespace

std::string tar_directory_blocking(const fs::path& dir) {
  std::string out;
  const std::string top = dir.filename().string();
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = top + "/" + fs::relative(e.path(), dir).string();
    if (name.size() >= 100) continue;  // ustar's name field; run files are far shorter
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream body;
    body << in.rdbuf();
    const std::string data = body.str();
    tar_header(out, name, data.size());
    out += data;
    out.append((512 - data.size() % 512) % 512, '\0');
  }
  out.append(1024, '\0');  // two zero blocks end the archive
  return out;
}

std::optional<fs::path> newest_recording_blocking(const fs::path& root, fs::file_time_type since) {
  std::optional<fs::path> best;
  fs::file_time_type best_time = since;
  std::error_code ec;
  for (const auto& run : fs::directory_iterator(root, ec)) {
    std::error_code ec2;
    for (const auto& f : fs::directory_iterator(run.path() / "maps", ec2)) {
      const std::string name = f.path().filename().string();
      if (name.rfind("recorded-", 0) != 0 || f.path().extension() != ".wyp") continue;
      const auto t = f.last_write_time();
      if (t >= best_time) {
        best_time = t;
        best = f.path();
      }
    }
  }
  return best;
}

}  // namespace fsae::op
