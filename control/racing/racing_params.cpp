#include "control/racing/racing_params.hpp"

namespace fsae::control::racing {

const config::Section<RacingConfig>& racing_section() {
  using P = RacingConfig;
  using config::real;
  static const config::Section<P> section{
      "control.racing",
      {// 1.4 m: a typical small FSAE car's track (about 1.2 m) plus a tyre; measure the car.
       real("car_width_m", &P::car_width_m, "m", 0.5, 3, 1.4,
            "Car width, outside of tyre to outside of tyre"),
       // 0.3 m: issue 17's closest allowed approach to a track edge.
       real("edge_margin_m", &P::edge_margin_m, "m", 0, 3, 0.3,
            "Clearance kept between the car's side and a road edge"),
       // 0.5 m: on the line with only edge_margin_m, the body crossed the edges by 0.15-0.26 m
       // with the consumer GPS (tracking error about 0.5 m); the line kept 0.8 m from them had
       // 0.31-0.58 m left (fsae-bench-drive, 2026-12-21). The bound keeps edge_margin_m alone.
       real("tracking_allowance_m", &P::tracking_allowance_m, "m", 0, 3, 0.5,
            "Clearance the map's racing line keeps beyond edge_margin_m for tracking error "
            "(less where the road is too narrow)"),
       // 1 m: fine against FSAE radii (>= 4.5 m), a few hundred offsets per lap.
       real("spacing_m", &P::spacing_m, "m", 0.25, 5, 1.0,
            "Spacing of the resampled centre line and the racing line's points"),
       real("grip_fraction", &P::grip_fraction, "", 0.05, 1, 1.0,
            "Share of the tyres' friction (mu * g) the speed profile uses"),
       // The minimum-curvature line is not the fastest: on the paper loop it swings 11 m longer
       // round both ends, and a line weighted towards the shortest path laps 3-4 % quicker.
       config::flag("line_search", &P::line_search, true,
                    "Fastest lap among lines weighting curvature against length (false: minimum "
                    "curvature only)")}};
  return section;
}

}  // namespace fsae::control::racing
