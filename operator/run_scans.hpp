#pragma once
// A run's lidar scans for the console's viewer (operator/API.md "Runs", GET .../scans):
// captures/lidar.cap indexed once per run (the file offset and read time of every scan and
// object-list record), the index kept in a small LRU cache, then one scan decoded per request
// through the car's own IBEO parser. Its points are placed in the map's local frame at the car's
// pose from cycles.bin (the first cycle released at or after the scan's arrival: the estimate
// the car published once it had the scan) and the lidar's mount from the run's config.toml
// ([vehicle]); its road edges are what the car's detector (estimation/road_edges) finds in this
// one scan, and its posts what the car's fence-post tracker (estimation/objects) holds from the
// object lists of the max_age_s before it. Blocking file I/O; thread-safe.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <list>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace fsae::op {

// What a scan request could not answer, with the HTTP status it maps to: 404 (no lidar
// capture, index out of range), 422 (a corrupt capture: the offset named), 409 (a run whose
// cycle log or config does not load).
class ScanRequestError : public std::runtime_error {
 public:
  ScanRequestError(int http_status, const std::string& what)
      : std::runtime_error(what), status(http_status) {}
  int status;
};

struct RunScanIndex;  // run_scans.cpp

class RunScans {
 public:
  // Indexes of up to max_runs runs are kept (a 1-minute run's is ~30 kB plus its poses).
  explicit RunScans(std::size_t max_runs = 8);
  ~RunScans();
  RunScans(const RunScans&) = delete;
  RunScans& operator=(const RunScans&) = delete;

  // {"index", "count", "stamp_ns", "t_s", "pose", "points": [[east_m, north_m], ...],
  //  "total_points", "left_edge_m", "right_edge_m", "left_edge", "right_edge", "posts",
  //  "object_lists", "object_points"}.
  // A run still being written is indexed again when it has grown and scan `index` is at its
  // live end (its next scan or the cycle after that not yet indexed).
  // Throws ScanRequestError.
  [[nodiscard]] nlohmann::ordered_json scan_blocking(const std::filesystem::path& run_dir,
                                                     std::size_t index);

  // Index builds so far (a cached run is not rebuilt: tests and the benchmark read it).
  [[nodiscard]] std::uint64_t builds() const;

 private:
  // The cached index, or a new one when the run has grown in a way that could change scan
  // `index` (a scan near the live end of a run still being written).
  std::shared_ptr<const RunScanIndex> index_for(const std::filesystem::path& run_dir,
                                                std::size_t index);

  std::size_t max_runs_;
  mutable std::mutex mutex_;
  std::list<std::shared_ptr<const RunScanIndex>> cache_;  // most recently used first
  std::uint64_t builds_ = 0;
};

}  // namespace fsae::op
