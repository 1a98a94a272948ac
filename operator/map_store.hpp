#pragma once
// The map store: a directory of NAME.wyp files (version 2: everything a map holds), each save
// atomic (control/map's temp + fsync + rename) with the previous file kept as
// NAME.versions/N.wyp first. Blocking file I/O; thread-safe (one mutex: saves are rare).

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "control/map/map_types.hpp"

namespace fsae::op {

struct MapEntry {
  std::string name;
  std::size_t waypoints = 0;
  bool closed = false;
  double modified_s = 0;     // since the epoch
  std::size_t versions = 0;  // the current file and every kept previous one
};

class MapStore {
 public:
  // Creates the directory when missing; throws std::runtime_error naming it when it cannot.
  explicit MapStore(std::filesystem::path dir);

  // Maps whose file does not parse are listed with 0 waypoints, never hidden.
  [[nodiscard]] std::vector<MapEntry> list_blocking() const;
  [[nodiscard]] bool exists(const std::string& name) const;
  // "" on success, else the file's error ("maps/a.wyp:3: ...").
  [[nodiscard]] control::map::Status load_blocking(const std::string& name, msg::Map& out) const;
  // Keeps the previous version, then writes atomically. `versions` after the save.
  [[nodiscard]] control::map::Status save_blocking(const std::string& name, const msg::Map& m,
                                                   std::size_t& versions);
  [[nodiscard]] std::filesystem::path file_of(const std::string& name) const;

 private:
  [[nodiscard]] std::size_t versions_locked(const std::string& name) const;
  std::filesystem::path dir_;
  mutable std::mutex mutex_;
};

}  // namespace fsae::op
