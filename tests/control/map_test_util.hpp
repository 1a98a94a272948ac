#pragma once
// Small helpers shared by the map tests.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "control/map/geo.hpp"
#include "control/map/map_build.hpp"
#include "control/map/map_types.hpp"

namespace fsae::control::map::test {

// A map at the UWA datum with `n` waypoints on a line and two fence posts.
inline std::unique_ptr<Map> line_map(std::size_t n, double spacing_m = 5.5) {
  auto m = std::make_unique<Map>();
  m->datum = {-31.980569, 115.817807, 10.0};
  m->has_datum = true;
  for (std::size_t i = 0; i < n; ++i) {
    (void)append_waypoint(*m, {static_cast<double>(i) * spacing_m, 1.0}, i % 3 == 0 ? 4.0 : 0.0);
  }
  (void)append_point(*m, PointKind::fence_post, {3.0, 8.0});
  (void)append_point(*m, PointKind::fence_post, {-3.0, -8.0});
  return m;
}

// A fresh directory under the build's temp dir, removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "fsae-control-XXXXXX").string();
    path = ::mkdtemp(tmpl.data());
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace fsae::control::map::test
