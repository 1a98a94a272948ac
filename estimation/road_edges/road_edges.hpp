#pragma once
// Road edges from one lidar scan: the paper's algorithm (§3.3; original-system.md §4.5) per
// side, on the lowest usable layer with the others as fall-back.
//  1. Each layer's first-echo points are levelled by the vehicle's roll and pitch (the IMU's)
//     and the lidar's mounting. The original fitted forward distance against lateral position,
//     its roll and pitch being always zero; levelled, the points give the road's cross profile
//     directly, height against lateral, which a roll no longer tilts out of the thresholds
//     (3° of roll slants the forward-vs-lateral line past the original's 0.75 cut-off).
//  2. A seed window of seed_points near the scan centre whose least-squares line is flat
//     (|slope| < seed_max_slope, residual under break_residual_m) is the road under the car.
//  3. The fit grows point by point to each side separately (roads have cross-fall); the break
//     test uses the line through the last fit_window_points road points. A point
//     whose residual from the line exceeds max(break_residual_m, break_sigmas x RMS) leaves the
//     road; break_confirm_points such points among break_window_points mark a break. The edge
//     is then placed by a change point (change_point.hpp) over the road points before the
//     break and verge_points after it: the split into two lines, each with its own scatter,
//     that is the most likely, so a verge that leaves the road's line gradually (grass near
//     the road's level, a smooth verge tilting away) is located where its surface begins, not
//     where it first clears the threshold. Where the road's
//     line resumes after a break (resume_points in a row), the break was an obstacle or a hole.
//     Grass scatters the points, a curb steps them: both break the line. Growth stops at |slope| >
//     cutoff_slope or max_lateral_m.
//  4. The tracked edge (a Kalman filter of lateral position and velocity, paper eq. 6) is the
//     prior: a first break more than allowed_variation_m from it gives way to a later break
//     nearer it, as the paper's heuristics did with correlation peaks and dips. A track restarts
//     only on reacquire_scans gated-out detections that agree with each other.
// Pure, allocation-free after construction, time passed in.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "estimation/road_edges/road_edge_params.hpp"

namespace fsae::estimation {

// A scan point in the lidar frame (x forward, y left, z up), as drivers/ibeo's to_lidar_xyz
// gives it.
struct LidarScanPoint {
  float x_m = 0, y_m = 0, z_m = 0;
  std::uint8_t layer = 0;
  std::uint8_t echo = 0;  // 0 = first
};

struct RoadScanInput {
  std::int64_t time_ns = 0;
  double vehicle_roll_rad = 0;   // FRD: right side down positive
  double vehicle_pitch_rad = 0;  // FRD: nose up positive
  std::span<const LidarScanPoint> points;
};

struct EdgeEstimate {
  double distance_m = 0;  // from the lidar to the edge, perpendicular to the car, >= 0
  double sigma_m = 0;
  double lateral_velocity_mps = 0;  // the edge moving outwards positive
  double forward_m = 0;             // how far ahead the last detection lay
  double measured_m = 0;            // the last detection itself, before the filter
  bool detected_this_scan = false;
  bool stale = true;  // not detected within stale_after_s (or never)
  int layer = -1;     // the layer of the last detection
};

struct RoadEdges {
  std::int64_t time_ns = 0;
  EdgeEstimate left;
  EdgeEstimate right;
};

class RoadEdgeDetector {
 public:
  static constexpr std::size_t kLayers = 4;
  static constexpr std::size_t kMaxPointsPerLayer = 2048;
  static constexpr std::size_t kMaxBreaks = 4;

  explicit RoadEdgeDetector(const RoadEdgeParams& params);

  RoadEdges on_scan(const RoadScanInput& scan) noexcept;
  [[nodiscard]] RoadEdges estimate(std::int64_t now_ns) const noexcept;

 private:
  struct Planar {
    double lateral_m;  // left positive, level frame
    double forward_m;
    double height_m;  // up, relative to the lidar: the road's cross profile
  };
  struct Tracker {
    double pos_m = 0, vel_mps = 0;  // lateral distance and its rate, outward positive
    double p00_m2 = 0, p01_m2ps = 0, p11_m2ps2 = 0;  // their covariance
    std::int64_t last_update_ns = 0;
    bool started = false;
    std::int64_t last_detect_ns = -1;
    int layer = -1;
    double forward_m = 0;
    double measured_m = 0;
    int rejected = 0;       // consecutive measurements outside the gate that agree with each other
    double rejected_m = 0;  // the last of them
    bool detected = false;
  };
  struct Break {
    double distance_m;  // outwards from the lidar
    double forward_m;
    bool resumed;  // the road's line went on beyond it: an obstacle or a hole, not the edge
  };
  enum class Side { left, right };

  std::size_t project_layer(const RoadScanInput& scan, std::uint8_t layer) noexcept;
  bool find_seed(std::size_t n, std::size_t& begin) const noexcept;
  // Breaks found growing from the seed towards one side: lateral distances, nearest first.
  std::size_t grow(std::size_t n, std::size_t seed_begin, Side side,
                   std::array<Break, kMaxBreaks>& breaks) const noexcept;
  void predict(Tracker& t, std::int64_t now_ns) const noexcept;
  void update(Tracker& t, double measured_m) const noexcept;
  [[nodiscard]] EdgeEstimate to_estimate(const Tracker& t, std::int64_t now_ns) const noexcept;

  RoadEdgeParams params_;
  double cos_mount_roll_, sin_mount_roll_;
  std::array<Planar, kMaxPointsPerLayer> work_{};
  std::array<Tracker, 2> trackers_{};  // left, right
  std::int64_t last_scan_ns_ = 0;
};

}  // namespace fsae::estimation
