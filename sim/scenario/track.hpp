#pragma once
// The road of a scenario: a centreline polyline in the datum's ENU frame with a width on each
// side and a verge type per segment, and the height of the ground anywhere near it. The road
// is crowned (cross-fall from the centre line down to both edges); beyond an edge the verge is
// rough grass, a curb (a step up), or nothing (the edge height continues).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace fsae::sim {

enum class Verge : std::uint8_t { none, grass, curb };
[[nodiscard]] const char* to_string(Verge v);

struct TrackPoint {
  double east_m = 0;
  double north_m = 0;
  double left_m =
      4;  // road edge distance left of the centre line, for the segment that starts here
  double right_m = 4;
  Verge verge = Verge::grass;
};

struct TrackSurface {
  double cross_fall = 0.02;         // road height drop per metre from the centre line (2 %)
  double curb_height_m = 0.12;      // a typical kerb step
  double grass_roughness_m = 0.04;  // amplitude of the grass height noise
  double grass_cell_m = 0.3;        // its spatial scale
};

enum class SurfaceKind : std::uint8_t { road, grass, curb, ground };

struct TrackWhere {
  std::size_t segment = 0;
  double station_m = 0;     // along the centre line from the first point
  double offset_m = 0;      // signed, + left of the direction of travel
  double heading_rad = 0;   // ENU, of the segment
  double half_width_m = 0;  // on the side of offset
  Verge verge = Verge::none;
};

class Track {
 public:
  Track() = default;
  // Throws std::invalid_argument for fewer than 2 points or a zero-length segment.
  Track(std::vector<TrackPoint> points, bool closed, TrackSurface surface);

  [[nodiscard]] bool empty() const { return points_.size() < 2; }
  [[nodiscard]] std::size_t segments() const {
    return closed_ ? points_.size() : points_.size() - 1;
  }
  [[nodiscard]] double length_m() const { return length_m_; }
  [[nodiscard]] bool closed() const { return closed_; }
  [[nodiscard]] const std::vector<TrackPoint>& points() const { return points_; }
  [[nodiscard]] const TrackSurface& surface() const { return surface_; }

  // Nearest segment among all, or among `candidates` (a speed-up for ray casting).
  [[nodiscard]] TrackWhere locate(double east_m, double north_m) const;
  [[nodiscard]] TrackWhere locate(double east_m, double north_m,
                                  const std::vector<std::size_t>& candidates) const;
  // Segments with any point within radius_m of (east, north).
  [[nodiscard]] std::vector<std::size_t> segments_near(double east_m, double north_m,
                                                       double radius_m) const;

  // Ground height (up, metres, datum frame) and its kind at a point.
  [[nodiscard]] double height_m(const TrackWhere& where, double east_m, double north_m,
                                SurfaceKind* kind = nullptr) const;

  // Centre-line position and heading at a station (wraps on a closed track).
  void pose_at(double station_m, double& east_m, double& north_m, double& heading_rad) const;

 private:
  void locate_segment(std::size_t i, double e, double n, TrackWhere& w, double& best_d2) const;
  [[nodiscard]] double grass_noise(double e, double n) const;

  std::vector<TrackPoint> points_;
  std::vector<double> station_;  // station at each point
  bool closed_ = false;
  TrackSurface surface_;
  double length_m_ = 0;
};

}  // namespace fsae::sim
