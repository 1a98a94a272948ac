// The lidar path over loopback TCP with the test playing an IBEO Lux: scan frequency and start
// commands checked against their 0x2020 replies (answered, refused, silent, absent), then scans
// streamed into a ring by a ReaderThread and captured whole, one message per record.
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "drivers/capture/capture_format.hpp"
#include "drivers/reader/device_reader.hpp"
#include "drivers/reader/ibeo_configure.hpp"
#include "drivers/reader/reader_params.hpp"
#include "drivers/reader/reader_thread.hpp"
#include "drivers/transport/tcp_client.hpp"
#include "ipc/spsc_ring.hpp"
#include "tests/drivers/ibeo/ibeo_test_frames.hpp"
#include "tests/drivers/loopback_listener.hpp"

namespace fsae::drivers {
namespace {

namespace it = ibeo::test;
constexpr std::int64_t kMs = 1'000'000;

// A Lux behind a loopback listener. Each 0x2010 command gets a 0x2020 reply echoing its ID
// (with the error bit when it is `refuse_id`); after StartMeasure it sends `scans` scans, 20 ms
// apart, with a garbage burst between the first two that the reader must resynchronise past.
struct FakeLux {
  std::uint16_t refuse_id = 0xFFFF;
  bool silent = false;
  int scans = 0;

  FakeLux() : device_([this] { serve(); }) {}
  ~FakeLux() {
    stop_ = true;
    device_.join();
  }
  [[nodiscard]] std::uint16_t port() const { return listener_.port; }
  std::vector<std::uint16_t> commands_seen() {
    const std::lock_guard lock(mutex_);
    return seen_;
  }

 private:
  bool read_exact(int fd, std::uint8_t* p, std::size_t n) const {
    for (std::size_t got = 0; got < n;) {
      pollfd pfd{fd, POLLIN, 0};
      if (stop_) return false;
      if (::poll(&pfd, 1, 20) <= 0) continue;
      const ssize_t r = ::read(fd, p + got, n - got);
      if (r <= 0) return false;
      got += static_cast<std::size_t>(r);
    }
    return true;
  }

  void serve() {
    pollfd pfd{listener_.fd, POLLIN, 0};
    while (!stop_ && ::poll(&pfd, 1, 20) <= 0) {
    }
    if (stop_) return;
    const int fd = listener_.accept_one();
    std::uint8_t header[24];
    while (read_exact(fd, header, sizeof header)) {
      const std::size_t size = static_cast<std::size_t>(header[8]) << 24 | header[9] << 16 |
                               header[10] << 8 | header[11];
      std::vector<std::uint8_t> payload(size);
      if (!read_exact(fd, payload.data(), size) || size < 2) break;
      const auto id = static_cast<std::uint16_t>(payload[0] | payload[1] << 8);  // little-endian
      {
        const std::lock_guard lock(mutex_);
        seen_.push_back(id);
      }
      if (silent) continue;
      it::Bytes reply;
      it::le16(reply, id == refuse_id ? (id | 0x8000U) : id);
      send(fd, it::frame(0x2020, reply));
      if (id == 0x0020 && id != refuse_id) stream(fd);
    }
    ::close(fd);
  }

  void stream(int fd) const {
    for (int i = 0; i < scans && !stop_; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (i == 1) send(fd, {0x00, 0xAF, 0xFE, 0x12, 0x34});  // line noise, not a frame
      send(fd,
           it::frame(0x2202, it::scan_payload(it::small_scan(100U + static_cast<unsigned>(i)))));
    }
  }

  static void send(int fd, const it::Bytes& b) { (void)!::write(fd, b.data(), b.size()); }

  test::LoopbackListener listener_;
  std::mutex mutex_;
  std::vector<std::uint16_t> seen_;
  std::atomic<bool> stop_{false};
  std::thread device_;  // last: it uses everything above
};

StreamLink lidar_link(std::uint16_t port) {
  const TcpSettings s{"127.0.0.1", port, 500};
  return StreamLink(
      "lidar", [s](std::string& e) { return connect_tcp(s, e); },
      BackoffParams{50 * kMs, 200 * kMs});
}

TEST(ReaderLidar, StartsTheLuxThenStreamsScansAndCapturesWholeMessages) {
  FakeLux lux;
  lux.scans = 6;
  StreamLink link = lidar_link(lux.port());
  ibeo::IbeoParser parser;
  // Scans are ~80 kB each: the ring lives on the heap, as the loop's does in shared memory.
  using Ring = ipc::SpscRing<ibeo::IbeoScan, 8>;
  auto ring = std::make_unique<Ring>();
  auto router = [&](std::int64_t t, const auto& m) { return stamp_and_push(*ring, t, m); };
  const auto dir =
      std::filesystem::temp_directory_path() / ("fsae-lidar-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto capture_path = dir / "lidar.fsaecap";
  {
    CaptureWriter capture(capture_path, "lidar");
    DeviceReader reader(link, parser, router, 20, &capture);
    ReaderThread thread(
        "lidar-reader",
        reader_thread_config(reader_section().defaults(), ReaderDevice::lidar, false), 256 * 1024,
        [&] { return start_ibeo_blocking(link, parser, ibeo::ScanFrequency::hz_25, 500, 2).error; },
        [&](const std::atomic<bool>& stop) { reader.run_blocking(stop); });
    const auto started = thread.wait_started_blocking(5000);
    ASSERT_TRUE(started.has_value());
    ASSERT_EQ(*started, "");
    for (int i = 0; i < 400 && ring->size_approx() < 5; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    thread.request_stop();
  }  // joined, capture closed
  EXPECT_EQ(lux.commands_seen(), (std::vector<std::uint16_t>{0x0010, 0x0020}));
  std::vector<std::uint32_t> numbers;
  ibeo::IbeoScan scan;
  while (ring->try_pop(scan)) {
    numbers.push_back(scan.scan_number);
    EXPECT_EQ(scan.point_count, 3U);
    EXPECT_GT(scan.rx_time_ns, 0);
  }
  ASSERT_GE(numbers.size(), 5U);
  for (std::size_t i = 0; i < numbers.size(); ++i) EXPECT_EQ(numbers[i], numbers[0] + i);

  // Every record is one whole message (the start-up replies included), magic word first, and
  // the records decode again to the scans the ring received.
  ibeo::IbeoParser replay;
  std::size_t records = 0;
  std::vector<std::uint32_t> replayed;
  read_capture(capture_path, [&](std::int64_t rx_ns, std::span<const std::uint8_t> bytes) {
    ++records;
    EXPECT_GT(rx_ns, 0);
    ASSERT_GE(bytes.size(), 24U);
    EXPECT_EQ(bytes[0], 0xAF);
    EXPECT_EQ(bytes[3], 0xC2);
    const std::size_t size =
        static_cast<std::size_t>(bytes[8]) << 24 | bytes[9] << 16 | bytes[10] << 8 | bytes[11];
    EXPECT_EQ(bytes.size(), 24 + size) << "a record holds exactly one message";
    replay.feed(bytes, [&](const auto& m) {
      if constexpr (std::is_same_v<std::decay_t<decltype(m)>, ibeo::IbeoScan>) {
        replayed.push_back(m.scan_number);
      }
    });
  });
  EXPECT_EQ(replay.counters().resyncs, 0U) << "the line noise is not in the capture";
  EXPECT_GE(records, numbers.size());
  EXPECT_EQ(std::vector<std::uint32_t>(
                replayed.begin() + static_cast<std::ptrdiff_t>(replayed.size() - numbers.size()),
                replayed.end()),
            numbers);
  std::filesystem::remove_all(dir);
}

TEST(ReaderLidar, RefusedStartFailsNamingTheDeviceAndTheCommand) {
  FakeLux lux;
  lux.refuse_id = 0x0020;
  StreamLink link = lidar_link(lux.port());
  ibeo::IbeoParser parser;
  const IbeoStartResult r = start_ibeo_blocking(link, parser, ibeo::ScanFrequency::hz_12_5, 500, 3);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "lidar: StartMeasure refused (error bit set in the reply)");
  EXPECT_EQ(lux.commands_seen(), (std::vector<std::uint16_t>{0x0010, 0x0020})) << "no retry";
}

TEST(ReaderLidar, SilentLuxFailsAfterEveryAttempt) {
  FakeLux lux;
  lux.silent = true;
  StreamLink link = lidar_link(lux.port());
  ibeo::IbeoParser parser;
  const IbeoStartResult r = start_ibeo_blocking(link, parser, ibeo::ScanFrequency::hz_50, 100, 2);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "lidar: no reply to SetParameter(scan frequency) within 100 ms (2 attempts)");
  EXPECT_EQ(lux.commands_seen(), (std::vector<std::uint16_t>{0x0010, 0x0010}));
}

TEST(ReaderLidar, AbsentLuxFailsNamingIt) {
  std::uint16_t port = 0;
  {
    const test::LoopbackListener closed;  // a port that was free a moment ago
    port = closed.port;
  }
  StreamLink link = lidar_link(port);
  ibeo::IbeoParser parser;
  const IbeoStartResult r = start_ibeo_blocking(link, parser, ibeo::ScanFrequency::hz_25, 100, 1);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("lidar: cannot send SetParameter(scan frequency): ", 0), 0U) << r.error;
}

TEST(ReaderLidar, ScanFrequencyMustBeOneTheLuxTakes) {
  EXPECT_EQ(scan_frequency_from_hz(12.5), ibeo::ScanFrequency::hz_12_5);
  EXPECT_EQ(scan_frequency_from_hz(25), ibeo::ScanFrequency::hz_25);
  EXPECT_EQ(scan_frequency_from_hz(50), ibeo::ScanFrequency::hz_50);
  EXPECT_FALSE(scan_frequency_from_hz(30).has_value());
}

}  // namespace
}  // namespace fsae::drivers
