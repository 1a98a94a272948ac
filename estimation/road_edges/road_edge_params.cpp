#include "estimation/road_edges/road_edge_params.hpp"

namespace fsae::estimation {

const config::Section<RoadEdgeParams>& road_edge_section() {
  using P = RoadEdgeParams;
  static const config::Section<P> section{
      "estimation.road_edges",
      {
          // The UWA car's bracket tilted the Lux 4° down (PITCHDIFFIMU).
          config::real("mount_pitch_deg", &P::mount_pitch_deg, "deg", -30.0, 30.0, 4.0,
                       "Lidar tilt below the vehicle's level, down positive"),
          config::real("mount_roll_deg", &P::mount_roll_deg, "deg", -30.0, 30.0, 0.0,
                       "Lidar roll on its bracket, right side down positive"),
          config::real("max_range_m", &P::max_range_m, "m", 1.0, 200.0, 22.4,
                       "Points farther than this on the ground plane are ignored (original 22.4)"),
          config::integer("seed_points", &P::seed_points, "points", 3, 100, 12,
                          "Points in the flat seed window found near the scan centre (GROUPSIZE)"),
          config::real("seed_max_slope", &P::seed_max_slope, "", 0.01, 10.0, 0.4,
                       "Largest |slope| of the seed's height-vs-lateral line (MAX_SLOPE)"),
          config::real("cutoff_slope", &P::cutoff_slope, "", 0.01, 10.0, 0.75,
                       "Growth stops when the fit's |slope| exceeds this (CUTOFF_SLOPE)"),
          config::real("min_lateral_m", &P::min_lateral_m, "m", 0.0, 10.0, 0.75,
                       "An edge is at least this far to the side (MIN_X)"),
          config::real("max_lateral_m", &P::max_lateral_m, "m", 0.5, 50.0, 10.0,
                       "An edge is at most this far to the side (MAX_X)"),
          config::real("max_forward_m", &P::max_forward_m, "m", 1.0, 200.0, 20.0,
                       "An edge is at most this far ahead (MAX_Y)"),
          // Beyond the paper: the break test uses the line through the last points only, so a
          // crowned road's curvature and changing cross-fall do not read as an edge.
          config::integer("fit_window_points", &P::fit_window_points, "points", 4, 64, 24,
                          "Road points in the sliding fit that each new point is tested against"),
          // Beyond the paper: where collinearity ends. A point is off the road line when its
          // residual exceeds both break_residual_m and break_sigmas times the fit's RMS.
          config::real("break_residual_m", &P::break_residual_m, "m", 0.001, 5.0, 0.007,
                       "Smallest height residual that counts as leaving the road surface"),
          config::real("break_sigmas", &P::break_sigmas, "", 1.0, 20.0, 4.0,
                       "Residual, in fit RMS, that counts as leaving the road surface"),
          config::integer("break_window_points", &P::break_window_points, "points", 1, 32, 6,
                          "Points looked at from the first one off the road line"),
          config::integer("break_confirm_points", &P::break_confirm_points, "points", 1, 32, 3,
                          "Off-line points among them that make an edge (fewer are noise)"),
          config::integer("resume_points", &P::resume_points, "points", 1, 100, 8,
                          "Road points in a row after a break that make it an obstacle or hole"),
          config::integer("fold_points", &P::fold_points, "points", 3, 64, 20,
                          "Points past a break that, smooth as road on a new slope, make it the "
                          "crown crossed obliquely rather than an edge"),
          // Beyond the paper: the edge is placed by a change point (change_point.hpp) between
          // the road points before the break and this many verge points after it; 12 points
          // are about 0.7 m of verge at 14 m range and 0.25 deg (grass-road, 2026-12-14).
          config::integer("verge_points", &P::verge_points, "points", 4, 48, 12,
                          "Points past the break that the edge's change point sees as verge"),
          config::real("allowed_variation_m", &P::allowed_variation_m, "m", 0.05, 10.0, 1.5,
                       "A break this far from the tracked edge gives way to one nearer it"),
          config::integer("min_points", &P::min_points, "points", 3, 1000, 20,
                          "A layer with fewer usable points is skipped for the next one up"),
          config::real("kf_q_pos", &P::kf_q_pos, "m^2/s", 1e-9, 100.0, 0.02,
                       "Edge filter process noise, lateral position"),
          config::real("kf_q_vel", &P::kf_q_vel, "m^2/s^3", 1e-9, 100.0, 0.1,
                       "Edge filter process noise, lateral velocity"),
          config::real("kf_r_pos_m", &P::kf_r_pos_m, "m", 0.001, 10.0, 0.05,
                       "Edge filter measurement sigma"),
          config::real("gate_m", &P::gate_m, "m", 0.01, 10.0, 0.2,
                       "A detection farther than this (or 3 sigma) from the track is not used"),
          config::integer("reacquire_scans", &P::reacquire_scans, "scans", 1, 1000, 4,
                          "Gated-out scans in a row after which the track restarts there"),
          config::real("kf_init_left_m", &P::kf_init_left_m, "m", 0.0, 50.0, 2.0,
                       "Prior distance of the left edge before any detection (original 2)"),
          config::real("kf_init_right_m", &P::kf_init_right_m, "m", 0.0, 50.0, 2.0,
                       "Prior distance of the right edge before any detection (original 2)"),
          config::real("stale_after_s", &P::stale_after_s, "s", 0.01, 60.0, 0.5,
                       "An edge not detected for this long is stale"),
      }};
  return section;
}

}  // namespace fsae::estimation
