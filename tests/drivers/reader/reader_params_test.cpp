// [drivers.readers]: defaults, loading, the below-the-loop rule, and the thread set-up asked for.
#include "drivers/reader/reader_params.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "config/params.hpp"

namespace fsae::drivers {
namespace {

TEST(ReaderParams, DefaultsRunEveryReaderBelowTheDefaultLoop) {
  const ReaderParams r = reader_section().defaults();
  const rt::LoopParams loop = rt::loop_section().defaults();
  EXPECT_EQ(reader_section().table(), "drivers.readers");
  EXPECT_LT(r.lowlevel_priority, loop.fifo_priority);
  EXPECT_NO_THROW(check_below_loop(r, loop));
}

TEST(ReaderParams, AReaderAtOrAboveTheLoopIsRejectedNamingBothKeys) {
  ReaderParams r = reader_section().defaults();
  rt::LoopParams loop = rt::loop_section().defaults();
  loop.fifo_priority = 80;
  r.imu_priority = 79;
  EXPECT_NO_THROW(check_below_loop(r, loop));
  r.imu_priority = 80;
  try {
    check_below_loop(r, loop);
    ADD_FAILURE() << "a reader at the loop's priority was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "drivers.readers.imu_priority = 80 must be below loop.fifo_priority = 80");
  }
  loop.fifo_priority = 0;  // the loop on SCHED_OTHER: nothing to order against
  EXPECT_NO_THROW(check_below_loop(r, loop));
}

TEST(ReaderParams, ThreadConfigCarriesTheDevicesPriorityAndHalfTheStackPrefaulted) {
  ReaderParams r = reader_section().defaults();
  r.gps_priority = 11;
  r.imu_priority = 12;
  r.lidar_priority = 13;
  r.lowlevel_priority = 14;
  r.cpu = 1;
  r.stack_kib = 512;
  EXPECT_EQ(reader_thread_config(r, ReaderDevice::gps, false).fifo_priority, 11);
  EXPECT_EQ(reader_thread_config(r, ReaderDevice::imu, false).fifo_priority, 12);
  EXPECT_EQ(reader_thread_config(r, ReaderDevice::lidar, false).fifo_priority, 13);
  const rt::RtThreadConfig c = reader_thread_config(r, ReaderDevice::lowlevel, true);
  EXPECT_EQ(c.fifo_priority, 14);
  EXPECT_EQ(c.cpu, 1);
  EXPECT_EQ(c.prefault_stack_bytes, 256U * 1024U);
  EXPECT_TRUE(c.require_rt);
  EXPECT_STREQ(to_string(ReaderDevice::lowlevel), "lowlevel");
}

TEST(ReaderParams, LoadsFromTomlAndRejectsOutOfRange) {
  ReaderParams r{};
  config::Loader loader;
  loader.bind(reader_section(), r);
  loader.load_string("[drivers.readers]\ngps_priority = 5\nread_timeout_ms = 50\n", "t.toml");
  EXPECT_EQ(r.gps_priority, 5);
  EXPECT_EQ(r.read_timeout_ms, 50);
  EXPECT_THROW(loader.load_string("[drivers.readers]\ngps_priority = 98\n", "t.toml"),
               config::ConfigError);
  EXPECT_THROW(loader.load_string("[drivers.readers]\nstack_kib = 64\n", "t.toml"),
               config::ConfigError);
}

}  // namespace
}  // namespace fsae::drivers
