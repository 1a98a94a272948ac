#include "drivers/capture/capture_format.hpp"

#include <sys/types.h>

#include <array>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "drivers/byte_order.hpp"

namespace fsae::drivers {
namespace {

using FilePtr = std::unique_ptr<std::FILE, decltype(&std::fclose)>;

}  // namespace

CaptureWriter::CaptureWriter(const std::filesystem::path& path, const std::string& device_name,
                             const std::string& setup_toml)
    : path_(path.string()) {
  const std::size_t header_bytes = 20 + device_name.size() + setup_toml.size();
  if (device_name.size() > 256 || header_bytes > kCaptureMaxHeaderBytes) {
    throw std::runtime_error(path_ + ": capture header of " + std::to_string(header_bytes) +
                             " bytes (device name at most 256, whole header at most " +
                             std::to_string(kCaptureMaxHeaderBytes) + ")");
  }
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path_ + ": cannot create capture file");
  std::array<std::uint8_t, 20> header{};
  std::memcpy(header.data(), kCaptureMagic, 8);
  put_le32(header.data() + 8, static_cast<std::uint32_t>(header_bytes));
  put_le32(header.data() + 12, kCaptureVersion);
  put_le32(header.data() + 16, static_cast<std::uint32_t>(device_name.size()));
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size() ||
      std::fwrite(device_name.data(), 1, device_name.size(), file_) != device_name.size() ||
      std::fwrite(setup_toml.data(), 1, setup_toml.size(), file_) != setup_toml.size()) {
    std::fclose(file_);
    file_ = nullptr;
    throw std::runtime_error(path_ + ": cannot write capture header");
  }
}

CaptureWriter::~CaptureWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

bool CaptureWriter::append(std::int64_t rx_time_ns, std::span<const std::uint8_t> bytes) {
  std::array<std::uint8_t, 12> head{};
  put_le64(head.data(), static_cast<std::uint64_t>(rx_time_ns));
  put_le32(head.data() + 8, static_cast<std::uint32_t>(bytes.size()));
  if (std::fwrite(head.data(), 1, head.size(), file_) != head.size()) return false;
  // An empty span may carry a null pointer, which fwrite must not be given.
  return bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), file_) == bytes.size();
}

void CaptureWriter::flush() {
  std::fflush(file_);
}

bool looks_like_capture(std::span<const std::uint8_t> head) {
  return head.size() >= 8 && std::memcmp(head.data(), kCaptureMagic, 8) == 0;
}

namespace {

// Reads and checks the header; leaves the file at the first record.
CaptureSummary read_header(std::FILE* f, const std::string& name, std::uint32_t& header_bytes) {
  std::array<std::uint8_t, 16> header{};
  if (std::fread(header.data(), 1, 16, f) != 16 || !looks_like_capture(header)) {
    throw std::runtime_error(name + ": not a capture file (no FSAECAP1 header)");
  }
  header_bytes = le32(header.data() + 8);
  CaptureSummary summary;
  summary.version = le32(header.data() + 12);
  if (summary.version != 1 && summary.version != kCaptureVersion) {
    throw std::runtime_error(name + ": capture version " + std::to_string(summary.version) +
                             ", this build reads versions 1 and " +
                             std::to_string(kCaptureVersion));
  }
  std::size_t name_bytes = 0;
  std::size_t fixed = 16;
  if (summary.version == 1) {
    if (header_bytes < 16 || header_bytes > 16 + 256) {
      throw std::runtime_error(name + ": bad capture header length " +
                               std::to_string(header_bytes));
    }
    name_bytes = header_bytes - 16;
  } else {
    std::array<std::uint8_t, 4> n{};
    if (std::fread(n.data(), 1, 4, f) != 4) {
      throw std::runtime_error(name + ": capture header cut short");
    }
    fixed = 20;
    name_bytes = le32(n.data());
    if (header_bytes > kCaptureMaxHeaderBytes || name_bytes > 256 ||
        header_bytes < fixed + name_bytes) {
      throw std::runtime_error(name + ": bad capture header (length " +
                               std::to_string(header_bytes) + ", name " +
                               std::to_string(name_bytes) + " bytes)");
    }
  }
  summary.device_name.resize(name_bytes);
  summary.setup_toml.resize(header_bytes - fixed - name_bytes);
  if (std::fread(summary.device_name.data(), 1, name_bytes, f) != name_bytes ||
      std::fread(summary.setup_toml.data(), 1, summary.setup_toml.size(), f) !=
          summary.setup_toml.size()) {
    throw std::runtime_error(name + ": capture header cut short");
  }
  return summary;
}

}  // namespace

CaptureSummary read_capture_header(const std::filesystem::path& path) {
  const std::string name = path.string();
  FilePtr f(std::fopen(name.c_str(), "rb"), &std::fclose);
  if (!f) throw std::runtime_error(name + ": cannot open capture");
  std::uint32_t header_bytes = 0;
  return read_header(f.get(), name, header_bytes);
}

CaptureReader::CaptureReader(const std::filesystem::path& path) : name_(path.string()) {
  file_ = std::fopen(name_.c_str(), "rb");
  if (file_ == nullptr) throw std::runtime_error(name_ + ": cannot open capture");
  std::uint32_t header_bytes = 0;
  try {
    summary_ = read_header(file_, name_, header_bytes);
  } catch (...) {
    std::fclose(file_);
    throw;
  }
  offset_ = header_bytes;
}

CaptureReader::~CaptureReader() {
  if (file_ != nullptr) std::fclose(file_);
}

bool CaptureReader::next(std::int64_t& rx_time_ns, std::span<const std::uint8_t>& bytes) {
  std::array<std::uint8_t, 12> head{};
  const std::size_t got = std::fread(head.data(), 1, head.size(), file_);
  if (got == 0) return false;
  if (got != head.size()) {
    summary_.truncated = true;
    return false;
  }
  const auto length = le32(head.data() + 8);
  if (length > kCaptureMaxRecordBytes) {
    throw std::runtime_error(name_ + ": record at offset " + std::to_string(offset_) + " claims " +
                             std::to_string(length) + " bytes (corrupt capture)");
  }
  payload_.resize(length);
  if (std::fread(payload_.data(), 1, length, file_) != length) {
    summary_.truncated = true;
    return false;
  }
  rx_time_ns = static_cast<std::int64_t>(le64(head.data()));
  bytes = {payload_.data(), payload_.size()};
  ++summary_.records;
  summary_.bytes += length;
  offset_ += 12 + length;
  return true;
}

void CaptureReader::seek_blocking(std::uint64_t offset) {
  if (offset > static_cast<std::uint64_t>(std::numeric_limits<off_t>::max()) ||
      ::fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0) {
    throw std::runtime_error(name_ + ": cannot seek to offset " + std::to_string(offset));
  }
  offset_ = offset;
}

CaptureSummary read_capture(const std::filesystem::path& path, const CaptureRecordSink& sink) {
  CaptureReader reader(path);
  std::int64_t rx_time_ns = 0;
  std::span<const std::uint8_t> bytes;
  while (reader.next(rx_time_ns, bytes)) sink(rx_time_ns, bytes);
  return reader.summary();
}

}  // namespace fsae::drivers
