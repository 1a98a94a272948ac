// The run directory's writer: reads teed through the chunk rings come back as the same capture
// records (markers included); a full ring drops a whole record, never part of one; past its
// cap the writer stops recording with one named warning while the producers' pushes keep
// succeeding (the loop is never blocked), and the summary says so; the logs' readers name a
// foreign or cut-short file.
#include "car/run/run_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "car/app/control_job.hpp"
#include "car/run/run_files.hpp"

namespace fsae::car {
namespace {

namespace fs = std::filesystem;

class RunWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("fsae-run-writer-" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::unique_ptr<RunWriter> make(double max_mb) {
    RunSettings s;
    s.root = root_;
    s.max_mb = max_mb;
    s.config_toml = "# test\n";
    s.setup_toml = {"[drivers.nmea]\n", "", "[drivers.ibeo]\n", ""};
    return std::make_unique<RunWriter>(s, *rings_,
                                       [this](const std::string& w) { warnings_.push_back(w); });
  }

  fs::path root_;
  std::unique_ptr<RunRings> rings_ = std::make_unique<RunRings>();
  std::vector<std::string> warnings_;
};

std::vector<std::uint8_t> pattern(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 7 + 3);
  return v;
}

TEST_F(RunWriterTest, TeedRecordsComeBackWholeMarkersIncluded) {
  auto w = make(100);
  const std::vector<std::uint8_t> big = pattern(3 * CaptureChunk::kBytes + 17);  // 4 chunks
  const std::vector<std::uint8_t> small = pattern(5);
  ASSERT_TRUE(rings_->lidar_tee.append(11, big));
  ASSERT_TRUE(rings_->lidar_tee.append(12, {}));  // "stream starts here"
  ASSERT_TRUE(rings_->lidar_tee.append(13, small));
  w->stop_blocking();
  std::vector<std::pair<std::int64_t, std::vector<std::uint8_t>>> got;
  const drivers::CaptureSummary s = drivers::read_capture(
      w->dir() / "captures" / "lidar.cap", [&](std::int64_t rx, std::span<const std::uint8_t> b) {
        got.emplace_back(rx, std::vector<std::uint8_t>(b.begin(), b.end()));
      });
  EXPECT_EQ(s.device_name, "lidar");
  EXPECT_EQ(s.setup_toml, "[drivers.ibeo]\n");
  ASSERT_EQ(got.size(), 3U);
  EXPECT_EQ(got[0], (std::pair{std::int64_t{11}, big}));
  EXPECT_EQ(got[1], (std::pair{std::int64_t{12}, std::vector<std::uint8_t>{}}));
  EXPECT_EQ(got[2], (std::pair{std::int64_t{13}, small}));
  EXPECT_EQ(w->totals().capture_records_written, 3U);
  EXPECT_TRUE(fs::exists(w->dir() / "config.toml"));
  EXPECT_TRUE(fs::is_directory(w->dir() / "maps"));
}

TEST_F(RunWriterTest, AFullRingDropsTheWholeRecordAndCountsIt) {
  auto w = make(100);
  const std::vector<std::uint8_t> one = pattern(10);
  std::size_t accepted = 0;
  while (rings_->gps_tee.append(1, one)) ++accepted;
  EXPECT_EQ(accepted, SerialCaptureRing::capacity());
  EXPECT_EQ(rings_->gps_tee.dropped(), 1U);
  // Room for one chunk only: a two-chunk record is refused whole.
  CaptureChunk c;
  ASSERT_TRUE(rings_->gps_capture.try_pop(c));
  EXPECT_FALSE(rings_->gps_tee.append(2, pattern(CaptureChunk::kBytes + 1)));
  EXPECT_EQ(rings_->gps_capture.size_approx(), SerialCaptureRing::capacity() - 1);
  EXPECT_EQ(rings_->gps_tee.dropped(), 2U);
  w->stop_blocking();
  EXPECT_EQ(w->totals().capture_dropped[0], 2U);
  EXPECT_EQ(w->totals().capture_records_written, SerialCaptureRing::capacity() - 1);
}

TEST_F(RunWriterTest, PastItsCapRecordingStopsWithOneWarningAndTheLoopIsNeverBlocked) {
  auto w = make(1.0);  // 1 MB: about 2 800 cycle records
  const std::size_t total = 4000, batch = 500;
  msg::CycleRecord r{};
  std::size_t refused = 0;
  for (std::size_t k = 0; k < total; ++k) {
    r.cycle = k + 1;
    if (!rings_->cycles.try_push(r)) ++refused;
    if ((k + 1) % batch == 0) w->drain_once();  // the writer thread's poll
  }
  w->stop_blocking();
  EXPECT_EQ(refused, 0U) << "the loop's pushes never fail: the capped writer keeps draining";
  ASSERT_EQ(warnings_.size(), 1U);
  EXPECT_NE(warnings_[0].find("run directory cap of 1 MB reached: recording stopped; the car "
                              "keeps driving"),
            std::string::npos)
      << warnings_[0];
  const RunTotals t = w->totals();
  EXPECT_TRUE(t.capped);
  EXPECT_LE(t.bytes_written, 1'000'000U);
  EXPECT_GT(t.cycles_written, 2000U);
  EXPECT_LT(t.cycles_written, total);
  EXPECT_EQ(t.cycles_written + t.not_written_after_cap, total);
  const nlohmann::ordered_json j = to_run_json(t, w->dir().string());
  EXPECT_EQ(j["recording_stopped_at_cap"], true);
  const CycleLog log = read_cycle_log(w->dir() / "cycles.bin");
  EXPECT_EQ(log.cycles.size(), t.cycles_written);
  EXPECT_EQ(log.cycles.back().cycle, t.cycles_written) << "the first records are kept, in order";
}

TEST_F(RunWriterTest, LogReadersNameAForeignVersionAndLeaveOutAPartRecord) {
  auto w = make(100);
  msg::RunEvent e{};
  e.kind = static_cast<std::uint32_t>(msg::RunEventKind::ring_drop);
  ASSERT_TRUE(rings_->loop_events.try_push(e));
  w->stop_blocking();
  const fs::path events = w->dir() / "events.bin";
  w.reset();
  std::ofstream(events, std::ios::app | std::ios::binary) << "cut";
  const EventLog log = read_event_log(events);
  EXPECT_EQ(log.events.size(), 1U);
  EXPECT_EQ(log.partial_bytes, 3U);
  {
    std::fstream f(events, std::ios::in | std::ios::out | std::ios::binary);
    const std::uint32_t version = 99;
    f.seekp(8);
    f.write(reinterpret_cast<const char*>(&version), sizeof version);
  }
  try {
    (void)read_event_log(events);
    FAIL() << "a foreign version was read";
  } catch (const std::runtime_error& x) {
    EXPECT_NE(std::string(x.what()).find("record version 99"), std::string::npos) << x.what();
    EXPECT_NE(std::string(x.what()).find("reads version 1"), std::string::npos) << x.what();
  }
  EXPECT_THROW((void)read_cycle_log(events), std::runtime_error) << "wrong magic";
}

// cycles.bin of version 1 (352-byte records, before the route terms) is refused, the file
// and both layouts named, never misread as version 2 (written here as the old writer did).
TEST_F(RunWriterTest, AVersionOneCycleLogIsRefusedNamingTheFileAndBothVersions) {
  fs::create_directories(root_);
  const fs::path file = root_ / "v1-cycles.bin";
  {
    std::ofstream f(file, std::ios::binary);
    msg::RunFileHeader h{};
    std::memcpy(h.magic, msg::kCyclesMagic, sizeof h.magic);
    h.version = 1;
    h.record_bytes = 352;
    f.write(reinterpret_cast<const char*>(&h), sizeof h);
    const std::string records(3 * 352, '\0');
    f.write(records.data(), static_cast<std::streamsize>(records.size()));
  }
  try {
    (void)read_cycle_log(file);
    FAIL() << "a version-1 cycle log was read";
  } catch (const std::runtime_error& x) {
    const std::string what = x.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("record version 1 of 352 bytes"), std::string::npos) << what;
    EXPECT_NE(
        what.find("reads version 2 of " + std::to_string(sizeof(msg::CycleRecord)) + " bytes"),
        std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace fsae::car
