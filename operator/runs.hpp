#pragma once
// fsae-control's run directories (car.app.run_dir_root) for the console: the list, a run's
// summary.json, its cycles.bin as series (car/run/run_files.hpp reads it), a tar of the whole
// directory, and the newest recording control saved. Blocking file I/O.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace fsae::op {

// A run id is its directory name: [A-Za-z0-9_.-] only, never "." or "..".
[[nodiscard]] bool valid_run_id(const std::string& id);

// [{"id", "started", "seconds", "cycles", "killed"}], newest first. killed: no summary.json
// (the process did not reach its exit report).
[[nodiscard]] nlohmann::ordered_json list_runs_blocking(const std::filesystem::path& root);

// {"t_s", "east_m", ...} of operator/API.md, every `every`th cycle; cross_track_m and
// heading_error_rad are null where the car followed no route (NaN in cycles.bin).
// Throws std::runtime_error naming the file.
[[nodiscard]] nlohmann::ordered_json run_series_blocking(const std::filesystem::path& run_dir,
                                                         std::size_t every);

// The directory as a POSIX ustar archive (regular files, paths under the run's name).
[[nodiscard]] std::string tar_directory_blocking(const std::filesystem::path& dir);

// The newest <run>/maps/recorded-*.wyp written at or after `since` (file time), if any.
[[nodiscard]] std::optional<std::filesystem::path> newest_recording_blocking(
    const std::filesystem::path& root, std::filesystem::file_time_type since);

}  // namespace fsae::op
