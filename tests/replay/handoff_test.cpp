// What replay depends on beyond the bytes: the step reports the two hand-offs it read (the map
// thread's offer with its generation, the saver's hold on the recording), and the live rings
// and the replay's queues agree on which message a full ring dropped.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "car/replay/replay_streams.hpp"
#include "car/run/stream_routers.hpp"
#include "ipc/spsc_ring.hpp"
#include "tests/car/cycle_harness.hpp"

namespace fsae::car {
namespace {

using msg::CarMode;
using test::ScriptedCar;

TEST(CycleHandOffs, TheStepReportsTheOfferItReadWithItsGeneration) {
  ScriptedCar car;
  ASSERT_TRUE(car.settle());
  EXPECT_EQ(car.step().offer_seen, OfferSeen::none);
  EXPECT_EQ(car.out.offer_generation, 0U);
  ASSERT_EQ(car.cycle.offer_map_blocking(ScriptedCar::straight_map(), 7), "");
  EXPECT_EQ(car.step().offer_seen, OfferSeen::ready);
  EXPECT_EQ(car.out.offer_generation, 7U);
  EXPECT_EQ(car.step().offer_seen, OfferSeen::none) << "taken: the offer is gone";
  msg::Map bad = ScriptedCar::straight_map();
  bad.waypoints[2].pos.north_m = NAN;
  EXPECT_NE(car.cycle.offer_map_blocking(bad, 8), "");
  EXPECT_EQ(car.step().offer_seen, OfferSeen::rejected);
  EXPECT_EQ(car.out.offer_generation, 8U);
}

TEST(CycleHandOffs, TheStepReportsWhetherTheSaverStillHeldTheRecording) {
  ScriptedCar car;
  ASSERT_TRUE(car.settle());
  ASSERT_EQ(car.step({car.set_mode(CarMode::record)}).reply_count, 1U);
  car.speed_mps = 5.0;
  bool ready = false;
  for (int k = 0; k < 300; ++k) (void)car.step();
  ready = car.step({car.set_mode(CarMode::idle)}).recording_ready;
  ASSERT_TRUE(ready) << "a 15 m drive in record mode ends with a map";
  EXPECT_FALSE(car.out.recording_held_seen) << "read at the start of the step that ended it";
  EXPECT_TRUE(car.step().recording_held_seen);
  const CycleOutputs& busy = car.step({car.set_mode(CarMode::record)});
  ASSERT_EQ(busy.reply_count, 1U);
  EXPECT_EQ(busy.replies[0].refusal, static_cast<std::uint8_t>(msg::Refusal::busy));
  EXPECT_TRUE(busy.recording_held_seen);
  car.cycle.release_recording();
  EXPECT_FALSE(car.step().recording_held_seen);
}

// Live: a 2-slot ring numbering its pushes; replay: a queue told the dropped indices.
TEST(RingDrops, TheReplayQueueLeavesOutExactlyTheMessagesTheLiveRingRefused) {
  ipc::SpscRing<drivers::lowlevel::ErrorReport, 2> ring;
  std::vector<std::uint64_t> dropped;
  const auto on_drop = [&](msg::RunStream s, std::uint64_t i) {
    EXPECT_EQ(s, msg::RunStream::lowlevel_errors);
    dropped.push_back(i);
  };
  NumberedRing<decltype(ring), decltype(on_drop)> live{&ring, msg::RunStream::lowlevel_errors,
                                                       on_drop};
  ReplayQueue<drivers::lowlevel::ErrorReport> replay;
  std::vector<int> seen_live;
  drivers::lowlevel::ErrorReport e{};
  for (int k = 0; k < 7; ++k) {
    e.rx_time_ns = k;
    (void)live.try_push(e);
    if (k == 3) {  // the loop drains once in the middle
      drivers::lowlevel::ErrorReport out;
      while (ring.try_pop(out)) seen_live.push_back(static_cast<int>(out.rx_time_ns));
    }
  }
  drivers::lowlevel::ErrorReport out;
  while (ring.try_pop(out)) seen_live.push_back(static_cast<int>(out.rx_time_ns));
  EXPECT_EQ(dropped, (std::vector<std::uint64_t>{2, 3, 6}));
  replay.dropped = dropped;
  for (int k = 0; k < 7; ++k) {
    e.rx_time_ns = k;
    EXPECT_EQ(replay.try_push(e),
              !std::binary_search(dropped.begin(), dropped.end(), static_cast<std::uint64_t>(k)));
  }
  std::vector<int> seen_replay;
  for (const auto& r : replay.items) seen_replay.push_back(static_cast<int>(r.rx_time_ns));
  EXPECT_EQ(seen_replay, seen_live);
  EXPECT_EQ(seen_live, (std::vector<int>{0, 1, 4, 5}));
}

// A capture's zero-length record resets the replay's parser and GPS epoch assembler exactly as
// the reader did after the receiver's start-up: a GGA before it never pairs with an RMC after.
TEST(ReplaySource, AStreamStartMarkerResetsTheParserAndTheEpochAssembler) {
  namespace fs = std::filesystem;
  const auto sentence = [](const std::string& content) {
    char tail[8];
    std::snprintf(tail, sizeof tail, "*%02X\r\n", drivers::nmea::xor_checksum(content));
    return "$" + content + tail;
  };
  const std::string gga =
      sentence("GPGGA,123519.00,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,");
  const std::string rmc = sentence("GPRMC,123519.00,A,4807.038,N,01131.000,E,0.0,0.0,230394,,,A");
  const auto epochs = [&](bool marker) {
    const fs::path file =
        fs::temp_directory_path() / ("fsae-replay-source-" + std::to_string(::getpid()) + ".cap");
    {
      drivers::CaptureWriter w(file, "gps");
      const auto bytes = [](const std::string& s) {
        return std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(s.data()),
                                             s.size());
      };
      EXPECT_TRUE(w.append(1, bytes(gga)));
      if (marker) {
        EXPECT_TRUE(w.append(2, {}));
      }
      EXPECT_TRUE(w.append(3, bytes(rmc)));
    }
    ReplayTargets to;
    drivers::nmea::GpsEpochAssembler assembler;
    ReplaySource<drivers::nmea::Parser, GpsRouter<ReplayTargets>> source(
        file, std::make_unique<drivers::nmea::Parser>(), GpsRouter<ReplayTargets>{&to, &assembler},
        &assembler);
    while (source.pump()) {
    }
    fs::remove(file);
    return to.gps.items.size();
  };
  EXPECT_EQ(epochs(false), 1U) << "the pair makes an epoch without a marker between them";
  EXPECT_EQ(epochs(true), 0U);
}

}  // namespace
}  // namespace fsae::car
