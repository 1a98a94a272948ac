#include "tests/bench/estimation/figure_csv.hpp"

#include <stdexcept>

namespace fsae::bench {

CsvFile::CsvFile(const std::string& path, const char* header) : f_(std::fopen(path.c_str(), "w")) {
  if (!f_) throw std::runtime_error("cannot write " + path);
  std::fprintf(f_, "%s\n", header);
}

CsvFile::~CsvFile() {
  std::fclose(f_);
}

void write_heading_csv(const std::string& dir, const HeadingSeries& h) {
  const CsvFile out(dir + "/heading_by_speed.csv",
                    "speed_lo_mps,speed_hi_mps,gps_course_deg,imu_deg,paper_deg,ours_deg,samples");
  for (std::size_t b = 0; b < kSpeedBins; ++b) {
    std::fprintf(out.get(), "%g,%g,%.4f,%.4f,%.4f,%.4f,%zu\n", kSpeedBinEdges[b],
                 kSpeedBinEdges[b + 1], h.gps_course->rms(b), h.imu->rms(b), h.paper->rms(b),
                 h.ours->rms(b), h.ours->n[b]);
  }
}

void write_track_csv(const std::string& dir, const std::vector<TrackRow>& track,
                     const std::vector<GpsRow>& gps) {
  {
    const CsvFile out(dir + "/track.csv", "t_s,true_e,true_n,ours_e,ours_n,paper_e,paper_n");
    for (const TrackRow& r : track) {
      std::fprintf(out.get(), "%.2f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", r.t_s, r.true_e, r.true_n,
                   r.ours_e, r.ours_n, r.paper_e, r.paper_n);
    }
  }
  const CsvFile out(dir + "/gps.csv", "t_s,gps_e,gps_n,true_e,true_n");
  for (const GpsRow& r : gps) {
    std::fprintf(out.get(), "%.2f,%.3f,%.3f,%.3f,%.3f\n", r.t_s, r.gps_e, r.gps_n, r.true_e,
                 r.true_n);
  }
}

void write_scan_csv(const std::string& path, const std::vector<estimation::LidarScanPoint>& pts,
                    double t_s, double left_m, double right_m) {
  // The edges found go in every row, so one file holds the figure.
  const CsvFile out(path, "x_m,y_m,z_m,t_s,left_edge_m,right_edge_m");
  for (const estimation::LidarScanPoint& p : pts) {
    std::fprintf(out.get(), "%.3f,%.3f,%.3f,%.2f,%.3f,%.3f\n", p.x_m, p.y_m, p.z_m, t_s, left_m,
                 right_m);
  }
}

}  // namespace fsae::bench
