#pragma once
// The series behind the paper's figures, as CSV files for scripts/paper-figures: heading error
// by speed (Figure 2), one lidar scan with the edges found in it (Figure 7), the driven path as
// GPS, fused and true positions (Figure 13), and every scored road-edge detection.

#include <cstdio>
#include <string>
#include <vector>

#include "estimation/road_edges/road_edges.hpp"
#include "tests/bench/estimation/series.hpp"

namespace fsae::bench {

// A CSV file that closes itself; throws when it cannot be opened.
class CsvFile {
 public:
  CsvFile(const std::string& path, const char* header);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  [[nodiscard]] std::FILE* get() const { return f_; }

 private:
  std::FILE* f_;
};

struct HeadingSeries {
  const BinnedRms* gps_course;
  const BinnedRms* imu;
  const BinnedRms* paper;
  const BinnedRms* ours;
};
void write_heading_csv(const std::string& dir, const HeadingSeries& h);
void write_track_csv(const std::string& dir, const std::vector<TrackRow>& track,
                     const std::vector<GpsRow>& gps);
void write_scan_csv(const std::string& path, const std::vector<estimation::LidarScanPoint>& pts,
                    double t_s, double left_m, double right_m);

}  // namespace fsae::bench
