#include "car/run/run_files.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace fsae::car {
namespace {

namespace fs = std::filesystem;

constexpr char kMapMagic[8] = {'F', 'S', 'A', 'E', 'M', 'A', 'P', 'B'};

fs::path map_path(const fs::path& run_dir, std::uint32_t generation) {
  return run_dir / "maps" / ("offer-" + std::to_string(generation) + ".map");
}

std::vector<char> read_whole(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": missing or unreadable");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

template <class Record>
std::vector<Record> read_records(const fs::path& file, const char (&magic)[8],
                                 std::uint64_t& partial_bytes) {
  const std::vector<char> bytes = read_whole(file);
  msg::RunFileHeader h{};
  if (bytes.size() < sizeof h) {
    throw std::runtime_error(file.string() + ": " + std::to_string(bytes.size()) +
                             " bytes, shorter than its 16-byte header (truncated run?)");
  }
  std::memcpy(&h, bytes.data(), sizeof h);
  if (std::memcmp(h.magic, magic, sizeof h.magic) != 0) {
    throw std::runtime_error(file.string() + ": not a run log (expected magic " +
                             std::string(magic, 8) + ")");
  }
  if (h.version != Record::kVersion || h.record_bytes != sizeof(Record)) {
    throw std::runtime_error(file.string() + ": record version " + std::to_string(h.version) +
                             " of " + std::to_string(h.record_bytes) +
                             " bytes; this build reads "
                             "version " +
                             std::to_string(Record::kVersion) + " of " +
                             std::to_string(sizeof(Record)) + " bytes");
  }
  const std::size_t body = bytes.size() - sizeof h;
  std::vector<Record> out(body / sizeof(Record));
  if (!out.empty()) std::memcpy(out.data(), bytes.data() + sizeof h, out.size() * sizeof(Record));
  partial_bytes = body % sizeof(Record);
  return out;
}

}  // namespace

void write_offered_map(const fs::path& run_dir, const msg::Map& map, std::uint32_t generation) {
  const fs::path path = map_path(run_dir, generation);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  const std::uint32_t head[2] = {msg::Map::kVersion, static_cast<std::uint32_t>(sizeof map)};
  out.write(kMapMagic, sizeof kMapMagic);
  out.write(reinterpret_cast<const char*>(head), sizeof head);
  out.write(reinterpret_cast<const char*>(&map), sizeof map);
  if (!out) throw std::runtime_error(path.string() + ": cannot write the offered map");
}

void read_offered_map(const fs::path& run_dir, std::uint32_t generation, msg::Map& map) {
  const fs::path path = map_path(run_dir, generation);
  const std::vector<char> bytes = read_whole(path);
  std::uint32_t head[2] = {};
  if (bytes.size() != 16 + sizeof map || std::memcmp(bytes.data(), kMapMagic, 8) != 0) {
    throw std::runtime_error(path.string() + ": not an offered map of this build (" +
                             std::to_string(bytes.size()) + " bytes, expected " +
                             std::to_string(16 + sizeof map) + ")");
  }
  std::memcpy(head, bytes.data() + 8, sizeof head);
  if (head[0] != msg::Map::kVersion || head[1] != sizeof map) {
    throw std::runtime_error(path.string() + ": map version " + std::to_string(head[0]) +
                             ", this build reads version " + std::to_string(msg::Map::kVersion));
  }
  std::memcpy(&map, bytes.data() + 16, sizeof map);
}

CycleLog read_cycle_log(const fs::path& file) {
  CycleLog log;
  log.cycles = read_records<msg::CycleRecord>(file, msg::kCyclesMagic, log.partial_bytes);
  return log;
}

EventLog read_event_log(const fs::path& file) {
  EventLog log;
  log.events = read_records<msg::RunEvent>(file, msg::kEventsMagic, log.partial_bytes);
  return log;
}

}  // namespace fsae::car
