#include "drivers/capture/capture_format.hpp"

#include <array>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "drivers/byte_order.hpp"

namespace fsae::drivers {
namespace {

using FilePtr = std::unique_ptr<std::FILE, decltype(&std::fclose)>;

}  // namespace

CaptureWriter::CaptureWriter(const std::filesystem::path& path, const std::string& device_name)
    : path_(path.string()) {
  file_ = std::fopen(path_.c_str(), "wb");
  if (file_ == nullptr) throw std::runtime_error(path_ + ": cannot create capture file");
  std::array<std::uint8_t, 16> header{};
  std::memcpy(header.data(), kCaptureMagic, 8);
  put_le32(header.data() + 8, static_cast<std::uint32_t>(16 + device_name.size()));
  put_le32(header.data() + 12, kCaptureVersion);
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size() ||
      std::fwrite(device_name.data(), 1, device_name.size(), file_) != device_name.size()) {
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

CaptureSummary read_capture(const std::filesystem::path& path, const CaptureRecordSink& sink) {
  const std::string name = path.string();
  FilePtr f(std::fopen(name.c_str(), "rb"), &std::fclose);
  if (!f) throw std::runtime_error(name + ": cannot open capture");
  std::array<std::uint8_t, 16> header{};
  if (std::fread(header.data(), 1, 16, f.get()) != 16 || !looks_like_capture(header)) {
    throw std::runtime_error(name + ": not a capture file (no FSAECAP1 header)");
  }
  const auto header_bytes = le32(header.data() + 8);
  const auto version = le32(header.data() + 12);
  if (version != kCaptureVersion) {
    throw std::runtime_error(name + ": capture version " + std::to_string(version) +
                             ", this build reads version " + std::to_string(kCaptureVersion));
  }
  if (header_bytes < 16 || header_bytes > 16 + 256) {
    throw std::runtime_error(name + ": bad capture header length " + std::to_string(header_bytes));
  }
  CaptureSummary summary;
  summary.device_name.resize(header_bytes - 16);
  if (std::fread(summary.device_name.data(), 1, summary.device_name.size(), f.get()) !=
      summary.device_name.size()) {
    throw std::runtime_error(name + ": capture header cut short");
  }
  std::vector<std::uint8_t> payload;
  std::uint64_t offset = header_bytes;
  for (;;) {
    std::array<std::uint8_t, 12> head{};
    const std::size_t got = std::fread(head.data(), 1, head.size(), f.get());
    if (got == 0) break;
    if (got != head.size()) {
      summary.truncated = true;
      break;
    }
    const auto length = le32(head.data() + 8);
    if (length > kCaptureMaxRecordBytes) {
      throw std::runtime_error(name + ": record at offset " + std::to_string(offset) + " claims " +
                               std::to_string(length) + " bytes (corrupt capture)");
    }
    payload.resize(length);
    if (std::fread(payload.data(), 1, length, f.get()) != length) {
      summary.truncated = true;
      break;
    }
    sink(static_cast<std::int64_t>(le64(head.data())), payload);
    ++summary.records;
    summary.bytes += length;
    offset += 12 + length;
  }
  return summary;
}

}  // namespace fsae::drivers
