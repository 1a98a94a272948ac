#pragma once
// A run directory (car/run/README.md) as one MCAP file for Foxglove and Lichtblick:
//   /gps/fix          foxglove.LocationFix  each GPS epoch with a position, as the receiver said
//   /estimate/fix     foxglove.LocationFix  the fused position, through the run's datum (the
//                                           first fix the loop took, as ControlCycle sets it)
//   /estimate/pose    foxglove.PoseInFrame  the estimate in the run's ENU frame ("run_enu")
//   /cycle            fsae.Cycle            each cycle's modes, command and timing, for plots
//   /map              foxglove.GeoJSON      each map offered (maps/offer-<gen>.map), when taken
//   /lidar/points     foxglove.PointCloud   each IBEO scan in the lidar frame ("lidar")
//   /events           foxglove.Log          operator commands, ring drops, map offers
//   /raw/<device>     schema-less           each capture record's bytes exactly as read (a
//                                           zero-length message where a stream starts)
// The captures are decoded by the drivers' parsers configured from each capture's set-up, as
// fsae-replay does (car/replay/replay_streams.hpp). Messages go out in time order (a merge of
// the streams), so chunks cover short, mostly disjoint spans. The run's config.toml and
// summary.json travel as the metadata record "run".

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "car/mcap/mcap_writer.hpp"
#include "config/params.hpp"

namespace fsae::mcap {

// [tools.mcap]: fsae-mcap's parameters.
struct ExportParams {
  int chunk_kib;       // a chunk closes once its records reach this size
  bool allow_partial;  // export a run cut short (a part record at the end of a log or capture)
};
const config::Section<ExportParams>& export_section();

struct ExportResult {
  WriterTotals totals;
  std::map<std::string, std::uint64_t> topic_messages;  // every topic, zero counts included
  std::uint64_t run_dir_bytes = 0;
  std::uint64_t cycles = 0, events = 0;
  std::uint64_t points_skipped = 0;    // lidar points of a layer with no elevation
  std::vector<std::string> cut_short;  // files whose part record was left out (allow_partial)
  bool datum_known = false;
  double seconds = 0;  // wall time of the export
};

// Writes `out` atomically (mcap::Writer). Throws std::runtime_error naming what is wrong: no
// such directory, not a run directory (no config.toml), a missing or foreign log or capture,
// a log or capture cut short (unless allow_partial), an output that cannot be written; `out`
// is then left as it was. on_chunk: after each chunk reaches the temp file.
ExportResult export_run(const std::filesystem::path& run_dir, const std::filesystem::path& out,
                        const ExportParams& params,
                        const std::function<void(const ChunkInfo&)>& on_chunk = {});

}  // namespace fsae::mcap
