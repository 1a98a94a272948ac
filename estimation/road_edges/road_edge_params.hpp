#pragma once
// [estimation.road_edges]: the lidar's mounting, the paper's thresholds (original-system.md
// §4.5: 12-point seed, slope 0.4 and 0.75, 0.75..10 m laterally, 1.5 m allowed variation) and
// the edge Kalman filters.

#include <cstdint>

#include "config/params.hpp"

namespace fsae::estimation {

struct RoadEdgeParams {
  double mount_pitch_deg;
  double mount_roll_deg;
  double max_range_m;
  int seed_points;
  double seed_max_slope;
  double cutoff_slope;
  double min_lateral_m;
  double max_lateral_m;
  double max_forward_m;
  int fit_window_points;
  double break_residual_m;
  double break_sigmas;
  int break_window_points;
  int break_confirm_points;
  int resume_points;
  int fold_points;
  int verge_points;
  double allowed_variation_m;
  int min_points;
  double kf_q_pos;
  double kf_q_vel;
  double kf_r_pos_m;
  double gate_m;
  int reacquire_scans;
  double kf_init_left_m;
  double kf_init_right_m;
  double stale_after_s;
};

const config::Section<RoadEdgeParams>& road_edge_section();

}  // namespace fsae::estimation
