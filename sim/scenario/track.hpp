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

  // Nearest segment: through a grid of candidate lists within kIndexMarginM of the track
  // (exact: each cell lists every segment that can be nearest to a point in it), else all.
  [[nodiscard]] TrackWhere locate(double east_m, double north_m) const;
  // Lowest and highest ground anywhere (for bounding a ray's search).
  [[nodiscard]] double min_height_m() const;
  [[nodiscard]] double max_height_m() const;

  static constexpr double kIndexCellM = 2.5;
  static constexpr double kIndexMarginM = 100.0;

  // Ground height (up, metres, datum frame) and its kind at a point.
  [[nodiscard]] double height_m(const TrackWhere& where, double east_m, double north_m,
                                SurfaceKind* kind = nullptr) const;

  // Centre-line position and heading at a station (wraps on a closed track).
  void pose_at(double station_m, double& east_m, double& north_m, double& heading_rad) const;

 private:
  void locate_segment(std::size_t i, double e, double n, TrackWhere& w, double& best_d2) const;
  [[nodiscard]] double segment_distance(std::size_t i, double e, double n) const;
  void build_index();
  [[nodiscard]] double grass_noise(double e, double n) const;

  std::vector<TrackPoint> points_;
  std::vector<double> station_;  // station at each point
  bool closed_ = false;
  TrackSurface surface_;
  double length_m_ = 0;
  double max_half_width_m_ = 0;
  double grid_e0_m_ = 0, grid_n0_m_ = 0;
  std::size_t grid_w_ = 0, grid_h_ = 0;
  std::vector<std::vector<std::uint32_t>> grid_;
};

}  // namespace fsae::sim
