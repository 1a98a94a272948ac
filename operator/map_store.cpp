#include "operator/map_store.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "control/map/map_file.hpp"

namespace fsae::op {
namespace fs = std::filesystem;
namespace cm = control::map;

MapStore::MapStore(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw std::runtime_error(dir_.string() + ": cannot use as the map store: " + ec.message());
  }
}

fs::path MapStore::file_of(const std::string& name) const {
  return dir_ / (name + ".wyp");
}

bool MapStore::exists(const std::string& name) const {
  return fs::is_regular_file(file_of(name));
}

std::size_t MapStore::versions_locked(const std::string& name) const {
  std::size_t n = exists(name) ? 1 : 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_ / (name + ".versions"), ec)) {
    if (e.path().extension() == ".wyp") ++n;
  }
  return n;
}

std::vector<MapEntry> MapStore::list_blocking() const {
  std::lock_guard lock(mutex_);
  std::vector<MapEntry> out;
  auto m = std::make_unique<msg::Map>();
  for (const auto& e : fs::directory_iterator(dir_)) {
    if (!e.is_regular_file() || e.path().extension() != ".wyp") continue;
    MapEntry entry;
    entry.name = e.path().stem().string();
    if (cm::load_map_file_blocking(e.path(), *m).ok()) {
      entry.waypoints = m->waypoint_count;
      entry.closed = m->closed;
    }
    const auto mtime = fs::last_write_time(e.path());
    const auto sys = std::chrono::file_clock::to_sys(mtime);
    entry.modified_s = std::chrono::duration<double>(sys.time_since_epoch()).count();
    entry.versions = versions_locked(entry.name);
    out.push_back(entry);
  }
  std::sort(out.begin(), out.end(),
            [](const MapEntry& a, const MapEntry& b) { return a.name < b.name; });
  return out;
}

cm::Status MapStore::load_blocking(const std::string& name, msg::Map& out) const {
  std::lock_guard lock(mutex_);
  return cm::load_map_file_blocking(file_of(name), out);
}

cm::Status MapStore::save_blocking(const std::string& name, const msg::Map& m,
                                   std::size_t& versions) {
  std::lock_guard lock(mutex_);
  // Formatted first: a map the format refuses leaves the store as it was.
  std::string text;
  if (cm::Status s = cm::format_wyp(m, cm::WypVersion::v2, text); !s.ok()) return s;
  const fs::path file = file_of(name);
  if (exists(name)) {
    const fs::path kept = dir_ / (name + ".versions");
    std::error_code ec;
    fs::create_directories(kept, ec);
    const fs::path to = kept / (std::to_string(versions_locked(name)) + ".wyp");
    fs::copy_file(file, to, fs::copy_options::overwrite_existing, ec);
    if (ec)
      return cm::Status::failure(to.string() +
                                 ": cannot keep the previous version: " + ec.message());
  }
  if (cm::Status s = cm::write_file_atomic_blocking(file, text); !s.ok()) return s;
  versions = versions_locked(name);
  return cm::Status::success();
}

}  // namespace fsae::op
