#include "tests/mission/centre_line_map.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "control/control_params.hpp"
#include "control/map/map_file.hpp"
#include "control/map/recorder.hpp"
#include "sim/devices/geodesy.hpp"

namespace fsae::mission {

CentreLine write_centre_line_map(const sim::Scenario& scenario,
                                 const std::filesystem::path& map_file) {
  const auto& pts = scenario.track.points();
  if (pts.size() < 2) throw std::runtime_error(scenario.file + ": the track has no centre line");
  // From the track point nearest the start, in the track's order.
  std::size_t first = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto d = [&](std::size_t k) {
      return std::hypot(pts[k].east_m - scenario.start_east_m,
                        pts[k].north_m - scenario.start_north_m);
    };
    if (d(i) < d(first)) first = i;
  }
  const bool closed = scenario.track.closed();
  const std::size_t n = closed ? pts.size() + 1 : pts.size() - first;
  const sim::Datum datum(scenario.datum_lat_deg, scenario.datum_lon_deg, scenario.datum_alt_m);
  control::map::MapRecorder recorder(control::recording_section().defaults());
  CentreLine out;
  const auto geo = [&](double e, double nn) {
    const sim::Geodetic g = datum.to_geodetic(e, nn);
    return control::map::GeoPoint{g.lat_deg, g.lon_deg};
  };
  const auto& p0 = pts[first];
  control::map::Status st = recorder.start(geo(p0.east_m, p0.north_m), scenario.datum_alt_m);
  out.path.push_back({p0.east_m, p0.north_m});
  for (std::size_t k = 1; k < n && st.ok(); ++k) {
    const auto& a = pts[(first + k - 1) % pts.size()];
    const auto& b = pts[(first + k) % pts.size()];
    const double len = std::hypot(b.east_m - a.east_m, b.north_m - a.north_m);
    // 0.1 m steps, as a 100 Hz fix at 10 m/s would come; the last step lands on b.
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.1)));
    for (int s = 1; s <= steps && st.ok(); ++s) {
      const double u = static_cast<double>(s) / steps;
      const double e = a.east_m + u * (b.east_m - a.east_m),
                   nn = a.north_m + u * (b.north_m - a.north_m);
      st = recorder.update(geo(e, nn));
      const auto& last = out.path.back();
      if (std::hypot(e - last.east_m, nn - last.north_m) >= 0.2) out.path.push_back({e, nn});
    }
  }
  recorder.stop();
  if (!st.ok()) throw std::runtime_error("centre-line map: " + st.error);
  auto m = std::make_unique<control::map::Map>(recorder.map());  // bounded, but large
  m->closed = closed;
  st = control::map::save_map_file_blocking(map_file, *m);
  if (!st.ok()) throw std::runtime_error("centre-line map: " + st.error);
  out.map_file = map_file;
  return out;
}

}  // namespace fsae::mission
