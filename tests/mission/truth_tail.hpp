#pragma once
// fsae-sim's truth.csv (a row every 10 ms of simulated time), read as it grows. Columns are
// found by their header names, so a renamed or added column is named in the error rather than
// misread (the brake column is `brake_applied`, or `brake_interlock` before the fail-safe
// brake). Start-up and test side only: file I/O, allocates.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fsae::mission {

struct TruthSample {
  double time_s = 0;
  double east_m = 0, north_m = 0;
  double speed_mps = 0;  // |(vx, vy)|
  bool drive_power = false, brake_applied = false;
  std::int64_t seen_ns = 0;  // CLOCK_MONOTONIC when this process read it
};

class TruthTail {
 public:
  TruthTail() = default;
  ~TruthTail();
  TruthTail(const TruthTail&) = delete;
  TruthTail& operator=(const TruthTail&) = delete;

  // Opens the file (false while it does not exist yet); throws std::runtime_error naming the
  // file and the column when the header lacks one we need.
  bool open(const std::filesystem::path& path);
  // Reads the complete rows written since the last call into out (appended); a row that does
  // not parse throws, naming the file, the line and the text.
  void poll(std::vector<TruthSample>& out);

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::string partial_;
  std::size_t line_ = 0;
  int col_time_ = -1, col_e_ = -1, col_n_ = -1, col_vx_ = -1, col_vy_ = -1, col_power_ = -1,
      col_brake_ = -1;
  std::size_t columns_ = 0;
};

}  // namespace fsae::mission
