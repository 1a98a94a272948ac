#pragma once
// The drivable corridor of a track: its centre line resampled at an even spacing, with a unit
// normal at each sample and the offsets along it the car's centre may take (the road edges
// less half the car's width and a margin). Pure; allocates (it runs off the loop).

#include <cstddef>
#include <vector>

namespace fsae::control::racing {

// A centre-line point with the road's edge distances for the segment that starts here (the
// simulator's scenario tracks carry these: sim/scenario/track.hpp).
struct CentrePoint {
  double east_m = 0;
  double north_m = 0;
  double left_m = 0;
  double right_m = 0;
};

struct TrackInput {
  std::vector<CentrePoint> points;
  bool closed = false;
};

struct CorridorPoint {
  double east_m = 0;  // on the resampled centre line
  double north_m = 0;
  double normal_east = 0;  // unit, to the left of the direction of travel
  double normal_north = 0;
  double station_m = 0;          // along the given centre line from its first point
  double min_offset_m = 0;       // least offset along the normal (negative: right of centre)
  double max_offset_m = 0;       // most offset (positive: left)
  std::size_t source_point = 0;  // the input point whose segment holds this sample
};

struct Corridor {
  std::vector<CorridorPoint> points;
  bool closed = false;
  double centre_length_m = 0;
};

// Throws std::invalid_argument naming the problem: fewer than 3 points, a repeated point, a
// non-finite coordinate or width, a spacing <= 0, or a segment narrower than the car plus its
// margins (naming the point, its widths and what the car needs).
[[nodiscard]] Corridor make_corridor(const TrackInput& track, double spacing_m,
                                     double half_car_width_m, double edge_margin_m);

// Signed curvature (+ turning left) of the circle through a, b, c; 0 when two coincide.
[[nodiscard]] double menger_curvature_1pm(double ax, double ay, double bx, double by, double cx,
                                          double cy) noexcept;

// Signed curvature at each point of a polyline from the circle through it and its neighbours
// (an open line's ends copy their neighbour's) and the length of each segment (one per point on
// a closed line, one fewer on an open one).
void polyline_curvature(const std::vector<double>& east_m, const std::vector<double>& north_m,
                        bool closed, std::vector<double>& curvature_1pm,
                        std::vector<double>& segment_m);

// Sum of curvature^2 * segment length (1/m): how much a line turns, the quantity the
// minimum-curvature line makes small.
[[nodiscard]] double squared_curvature_integral(const std::vector<double>& curvature_1pm,
                                                const std::vector<double>& segment_m);

}  // namespace fsae::control::racing
