#pragma once
// Loading and saving map files. Blocking file I/O: host side only, never from the loop.

#include <filesystem>

#include "control/map/map_types.hpp"
#include "control/map/wyp_format.hpp"

namespace fsae::control::map {

// Maps larger than this are refused before parsing (a full map in version 2 is ~400 kB).
inline constexpr std::uintmax_t kMaxMapFileBytes = 8u << 20;

// Reads a `.wyp` file (any version) or, for a `.geojson`/`.json` name, GeoJSON.
[[nodiscard]] Status load_map_file_blocking(const std::filesystem::path& path, Map& out);

// Writes `text` so that `path` holds either its old content or all of `text`, never a part:
// a temporary file in the same directory, written and fsync'd, renamed over `path`, then the
// directory fsync'd so the rename itself survives a power cut. On any failure the temporary
// file is removed and `path` is untouched.
[[nodiscard]] Status write_file_atomic_blocking(const std::filesystem::path& path,
                                                std::string_view text);

// Formats the map for the file's extension (.geojson/.json: GeoJSON; else .wyp in `version`)
// and writes it atomically.
[[nodiscard]] Status save_map_file_blocking(const std::filesystem::path& path, const Map& m,
                                            WypVersion version = WypVersion::v2);

}  // namespace fsae::control::map
