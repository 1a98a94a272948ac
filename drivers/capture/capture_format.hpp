#pragma once
// Raw captures: the bytes a reader received, with their arrival times, so a drive can be
// decoded (fsae-decode) and replayed later exactly as it arrived.
//
// Layout (all integers little-endian):
//   file header  "FSAECAP1" (8 bytes), u32 header_bytes, u32 version (2), u32 name length,
//                the device name (ASCII, not terminated), then the device's set-up: the TOML
//                of the parameters the device was configured and parsed with (e.g. the
//                [drivers.xsens] table, which says the legacy MTData layout), up to
//                header_bytes. A capture decodes and replays without guessing its set-up.
//                Version 1 (still read): header_bytes = 16 + name length, no set-up.
//   each record  i64 rx_time_ns (CLOCK_MONOTONIC when the read returned), u32 length,
//                then `length` bytes exactly as read from the device. A record of length 0
//                (a read never returns zero bytes) marks "a stream starts here": the device's
//                start-up has just finished and its parser was reset (fsae-replay resets its
//                parser there too). Start-up bytes themselves are not captured.
// A file that ends inside a record is a capture cut short (power lost): readers stop at the
// last whole record and say so.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace fsae::drivers {

inline constexpr char kCaptureMagic[8] = {'F', 'S', 'A', 'E', 'C', 'A', 'P', '1'};
inline constexpr std::uint32_t kCaptureVersion = 2;
inline constexpr std::uint32_t kCaptureMaxHeaderBytes = 1U << 16;
inline constexpr std::uint32_t kCaptureMaxRecordBytes = 1U << 20;  // larger is corruption

// Where a reader tees what it read: a capture file (CaptureWriter) or, in fsae-control, a
// ring to the run directory's writer thread (car/run). append() must not block for long.
class CaptureTee {
 public:
  virtual ~CaptureTee() = default;
  // False when the record was not kept (disk full, ring full): the caller counts it.
  virtual bool append(std::int64_t rx_time_ns, std::span<const std::uint8_t> bytes) = 0;
};

// Appends records to a capture file. Writes through stdio buffering; flush() at a safe point.
class CaptureWriter final : public CaptureTee {
 public:
  // Creates (truncates) the file and writes its header; throws std::runtime_error naming it.
  // setup_toml: the device's parameters as TOML (config::Loader::print of its sections).
  CaptureWriter(const std::filesystem::path& path, const std::string& device_name,
                const std::string& setup_toml = "");
  CaptureWriter(const CaptureWriter&) = delete;
  CaptureWriter& operator=(const CaptureWriter&) = delete;
  ~CaptureWriter() override;

  // False when the write failed (disk full): the caller counts it and carries on.
  bool append(std::int64_t rx_time_ns, std::span<const std::uint8_t> bytes) override;
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

struct CaptureSummary {
  std::string device_name;
  std::string setup_toml;  // "" for a version-1 capture, which recorded none
  std::uint32_t version = 0;
  std::uint64_t records = 0;
  std::uint64_t bytes = 0;
  bool truncated = false;  // the file ended inside a record
};

using CaptureRecordSink =
    std::function<void(std::int64_t rx_time_ns, std::span<const std::uint8_t>)>;

// True when `head` (the first bytes of a file) starts with the capture magic.
[[nodiscard]] bool looks_like_capture(std::span<const std::uint8_t> head);

// Reads the header only (device name, set-up, version; records and bytes stay 0). Throws
// std::runtime_error naming the file for a bad or unsupported header.
CaptureSummary read_capture_header(const std::filesystem::path& path);

// Reads a capture one record at a time (fsae-replay pulls each stream as it needs it).
class CaptureReader {
 public:
  // Opens and reads the header; throws std::runtime_error naming the file (as read_capture).
  explicit CaptureReader(const std::filesystem::path& path);
  ~CaptureReader();
  CaptureReader(const CaptureReader&) = delete;
  CaptureReader& operator=(const CaptureReader&) = delete;

  // The next record into rx_time_ns and bytes (valid until the next call); false at the end
  // (summary().truncated says whether the file ended inside a record). Throws for a record
  // whose length is impossible, naming the file and offset.
  bool next(std::int64_t& rx_time_ns, std::span<const std::uint8_t>& bytes);
  [[nodiscard]] const CaptureSummary& summary() const noexcept { return summary_; }
  // The file offset of the next record (the header's end before the first), so a viewer can
  // index records once and come back to one (the console's lidar scrubber, operator/).
  [[nodiscard]] std::uint64_t offset() const noexcept { return offset_; }
  // Continues at `offset`, a record's start as offset() gave it; throws naming the file when
  // the seek fails. A wrong offset reads as a corrupt record (next() names it).
  void seek_blocking(std::uint64_t offset);

 private:
  std::FILE* file_ = nullptr;
  std::string name_;
  CaptureSummary summary_;
  std::uint64_t offset_ = 0;
  std::vector<std::uint8_t> payload_;
};

// Reads a whole capture, calling sink for each record in order. Throws std::runtime_error
// naming the file and offset for a bad header or an impossible record length.
CaptureSummary read_capture(const std::filesystem::path& path, const CaptureRecordSink& sink);

}  // namespace fsae::drivers
