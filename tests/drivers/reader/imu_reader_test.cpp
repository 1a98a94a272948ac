// The IMU path on a pty with the test playing an MTi: the configuration sequence run over the
// link by a ReaderThread (answered, refused, silent), then legacy MTData streamed into a ring.
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include "drivers/reader/device_reader.hpp"
#include "drivers/reader/reader_params.hpp"
#include "drivers/reader/reader_thread.hpp"
#include "drivers/reader/xsens_configure.hpp"
#include "drivers/xsens/xsens_params.hpp"
#include "ipc/spsc_ring.hpp"
#include "tests/drivers/fake_tty.hpp"
#include "tests/drivers/xsens/xsens_test_util.hpp"

namespace fsae::drivers {
namespace {

using xsens::test::Bytes;

// An MTi at the far end of a pty. It answers every command with its acknowledgement (MID + 1;
// ReqDID with a DeviceID), except `refuse_mid`, which gets Error 4, and streams `stream_frames`
// legacy MTData frames (the original car's 62-byte layout) once told GoToMeasurement.
struct FakeMti : test::FakeTty {
  std::uint8_t refuse_mid = 0xFF;
  bool silent = false;
  int stream_frames = 0;

  std::vector<std::uint8_t> commands_seen() {
    const std::lock_guard lock(mutex_);
    return seen_;
  }

  void start() {
    device_ = std::thread([this] { serve(); });
  }
  ~FakeMti() {
    stop_ = true;
    if (device_.joinable()) device_.join();
  }

 private:
  bool read_exact(std::uint8_t* p, std::size_t n) {
    for (std::size_t got = 0; got < n;) {
      pollfd pfd{master, POLLIN, 0};
      if (stop_) return false;
      if (::poll(&pfd, 1, 20) <= 0) continue;
      const ssize_t r = ::read(master, p + got, n - got);
      if (r <= 0) return false;
      got += static_cast<std::size_t>(r);
    }
    return true;
  }

  void send(const Bytes& b) const { (void)!::write(master, b.data(), b.size()); }

  void serve() {
    std::uint8_t head[4];
    while (read_exact(head, 1)) {
      if (head[0] != 0xFA || !read_exact(head + 1, 3)) continue;  // commands use short lengths
      std::vector<std::uint8_t> rest(head[3] + 1U);
      if (!read_exact(rest.data(), rest.size())) return;
      const std::uint8_t mid = head[2];
      {
        const std::lock_guard lock(mutex_);
        seen_.push_back(mid);
      }
      if (silent) continue;
      if (mid == refuse_mid) {
        send(xsens::test::frame(0x42, {0x04}));
        continue;
      }
      send(mid == 0x00 ? xsens::test::frame(0x01, {0x00, 0x36, 0x12, 0x34})
                       : xsens::test::frame(static_cast<std::uint8_t>(mid + 1), {}));
      if (mid == 0x10) stream();
    }
  }

  // At 100 Hz, as the device does: frames that arrived during the start-up exchange are parsed
  // and dropped by it, so a burst right behind the last Ack would partly vanish.
  void stream() const {
    for (int i = 0; i < stream_frames && !stop_; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      Bytes p;
      for (const float v : {0.5F, -1.25F, -9.75F}) xsens::test::put_f32(p, v);  // acc
      for (const float v : {0.125F, -0.25F, 2.0F}) xsens::test::put_f32(p, v);  // gyr
      for (const float v : {1.F, 0.F, 0.F, 0.F, 1.F, 0.F, 0.F, 0.F, 1.F}) {
        xsens::test::put_f32(p, v);
      }
      xsens::test::put16(p, static_cast<std::uint16_t>(100 + i));
      send(xsens::test::frame(0x32, p));
    }
  }

  std::mutex mutex_;
  std::vector<std::uint8_t> seen_;
  std::atomic<bool> stop_{false};
  std::thread device_;
};

struct ImuRig {
  explicit ImuRig(FakeMti& mti, double reply_timeout_s = 0.5)
      : link(test::serial_link("imu", mti.tty, 115200)),
        params(make_params(reply_timeout_s)),
        setup(xsens::make_device_setup(params)),
        configurator(setup, xsens::make_timing(params), link.name()),
        parser(xsens::make_parser_config(params)) {}

  static xsens::XsensParams make_params(double reply_timeout_s) {
    xsens::XsensParams p = xsens::xsens_params().defaults();
    p.reply_timeout_s = reply_timeout_s;
    p.attempts = 2;
    return p;
  }

  StreamLink link;
  xsens::XsensParams params;
  xsens::XsensDeviceSetup setup;
  xsens::XsensConfigurator configurator;
  xsens::XsensParser parser;
};

TEST(ReaderImu, ConfiguresTheOriginalCarsSequenceThenStreamsIntoTheRing) {
  FakeMti mti;
  mti.stream_frames = 10;
  mti.start();
  ImuRig rig(mti);
  ipc::SpscRing<xsens::XsensData, 16> ring;
  auto router = [&](std::int64_t t, const auto& m) { return stamp_and_push(ring, t, m); };
  DeviceReader reader(rig.link, rig.parser, router, 20);
  XsensConfigureResult configured;
  {
    ReaderParams rp = reader_section().defaults();
    ReaderThread thread(
        "imu-reader", reader_thread_config(rp, ReaderDevice::imu, false), 256 * 1024,
        [&] {
          configured = configure_xsens_blocking(rig.link, rig.parser, rig.configurator, rig.setup);
          return configured.error;
        },
        [&](const std::atomic<bool>& stop) { reader.run_blocking(stop); });
    const auto started = thread.wait_started_blocking(5000);
    ASSERT_TRUE(started.has_value()) << "start-up did not finish";
    ASSERT_EQ(*started, "");
    for (int i = 0; i < 400 && ring.size_approx() < 5; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (geteuid() == 0) {
      bool fifo = false;
      for (const auto& step : thread.setup_report().steps) {
        fifo = fifo || (step.step == "sched_fifo" && step.result == rt::StepResult::ok);
      }
      EXPECT_TRUE(fifo) << "root may use SCHED_FIFO: the reader thread should have";
    }
  }  // stops and joins the thread before the ring is read
  EXPECT_TRUE(configured.ok);
  EXPECT_EQ(configured.device_id, 0x00361234U);
  // GoToConfig, ReqDID, SetOutputMode, SetOutputSettings, SetPeriod, GoToMeasurement.
  EXPECT_EQ(mti.commands_seen(), (std::vector<std::uint8_t>{0x30, 0x00, 0xD0, 0xD2, 0x04, 0x10}));
  std::vector<xsens::XsensData> got;
  xsens::XsensData d;
  while (ring.try_pop(d)) got.push_back(d);
  ASSERT_GE(got.size(), 5U);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].sample_counter, got[0].sample_counter + i) << "none lost once streaming";
    EXPECT_EQ(got[i].accel_mps2, (std::array<double, 3>{0.5, -1.25, -9.75}));
    EXPECT_GT(got[i].rx_time_ns, 0);
  }
}

TEST(ReaderImu, RefusalFailsTheStartNamingTheDeviceAndTheStep) {
  FakeMti mti;
  mti.refuse_mid = 0xD2;  // SetOutputSettings
  mti.start();
  ImuRig rig(mti);
  const XsensConfigureResult r =
      configure_xsens_blocking(rig.link, rig.parser, rig.configurator, rig.setup);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("imu: SetOutputSettings refused: error 4", 0), 0U) << r.error;
}

TEST(ReaderImu, SilentDeviceFailsAfterEveryAttempt) {
  FakeMti mti;
  mti.silent = true;
  mti.start();
  ImuRig rig(mti, 0.1);
  const XsensConfigureResult r =
      configure_xsens_blocking(rig.link, rig.parser, rig.configurator, rig.setup);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "imu: no reply to GoToConfig within 0.1 s (2 attempts)");
}

TEST(ReaderImu, MissingDeviceFailsNamingIt) {
  StreamLink link = test::serial_link("imu", "/dev/serial/by-id/no-such-mti", 115200);
  xsens::XsensParams p = xsens::xsens_params().defaults();
  const xsens::XsensDeviceSetup setup = xsens::make_device_setup(p);
  xsens::XsensConfigurator c(setup, xsens::make_timing(p), link.name());
  xsens::XsensParser parser;
  const XsensConfigureResult r = configure_xsens_blocking(link, parser, c, setup);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.rfind("imu: cannot open: ", 0), 0U) << r.error;
}

}  // namespace
}  // namespace fsae::drivers
