// Replay as a process: fsae-replay on a real run directory (tests/real_run/real_run.hpp: fsae-sim
// + fsae-control with every device streaming, a map loaded, record mode while the simulated car
// is moved, idle again, so the run holds operator commands, a map offer and a saved recording;
// the fixture made once per CTest run) must find every cycle identical; a copy with one byte of
// one cycle's recorded command flipped must make it exit 1 naming that cycle.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "msg/cycle_record.hpp"
#include "tests/real_run/real_run.hpp"

namespace fsae::car {
namespace {

namespace fs = std::filesystem;

struct Finished {
  int code = -1;
  std::string out;
};

Finished run(const std::vector<std::string>& args, const fs::path& out_file) {
  const int code = fsae::test::run_command(args, out_file);
  return {code, fsae::test::read_all(out_file)};
}

class ReplayProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fsae-replay-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

TEST_F(ReplayProcess, EveryCycleOfARealRunReplaysBitForBitAndAFlippedByteIsNamed) {
  const fsae::test::RealRun made = fsae::test::shared_real_run(dir_ / "own-run");
  ASSERT_TRUE(made.error.empty()) << made.error;
  const fs::path run_dir = made.run_dir;
  for (const char* f :
       {"config.toml", "cycles.bin", "events.bin", "summary.json", "captures/gps.cap",
        "captures/imu.cap", "captures/lidar.cap", "captures/lowlevel.cap", "maps/offer-1.map"}) {
    EXPECT_TRUE(fs::exists(run_dir / f)) << f;
  }
  const nlohmann::json summary =
      nlohmann::json::parse(fsae::test::read_all(run_dir / "summary.json"));
  EXPECT_GT(summary["run"]["mb_per_min"].get<double>(), 0.0);
  EXPECT_EQ(summary["run"]["recording_stopped_at_cap"], false);
  const std::uint64_t cycles = summary["run"]["cycles_written"];
  EXPECT_GT(cycles, 500U);
  EXPECT_GE(summary["run"]["events_written"].get<std::uint64_t>(), 4U) << "commands and the offer";

  const Finished replay =
      run({FSAE_REPLAY_BINARY, run_dir.string(), "--json"}, dir_ / "replay.out");
  ASSERT_EQ(replay.code, 0) << replay.out;
  const nlohmann::json r = nlohmann::json::parse(replay.out);
  EXPECT_EQ(r["identical"], true);
  EXPECT_EQ(r["cycles"], cycles);
  EXPECT_EQ(r["matched"], cycles) << "100 % of cycles identical";
  std::printf(
      "replay: %llu cycles, %.3f s wall for %.2f s of run, %.1fx real time; run %.2f MB/min\n",
      static_cast<unsigned long long>(cycles), r["wall_s"].get<double>(), r["run_s"].get<double>(),
      r["speedup"].get<double>(), summary["run"]["mb_per_min"].get<double>());

  // One byte of one cycle's recorded command (its brake) flipped in a copy: named, exit 1.
  const fs::path flipped = dir_ / "flipped";
  fs::copy(run_dir, flipped, fs::copy_options::recursive);
  const std::size_t k = cycles / 2;
  msg::CycleRecord rec{};
  {
    std::fstream f(flipped / "cycles.bin", std::ios::in | std::ios::out | std::ios::binary);
    const auto at = static_cast<std::streamoff>(sizeof(msg::RunFileHeader) + k * sizeof rec);
    f.seekg(at);
    f.read(reinterpret_cast<char*>(&rec), sizeof rec);
    rec.command.brake_cmd = static_cast<std::uint8_t>(rec.command.brake_cmd ^ 0x01);
    f.seekp(at);
    f.write(reinterpret_cast<const char*>(&rec), sizeof rec);
  }
  const Finished bad = run({FSAE_REPLAY_BINARY, flipped.string()}, dir_ / "bad.out");
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_NE(bad.out.find("cycle " + std::to_string(rec.cycle) + " differs in command.brake_cmd"),
            std::string::npos)
      << bad.out;

  // A run directory cut short (its cycle log gone) is named, not a crash.
  fs::remove(flipped / "cycles.bin");
  const Finished cut = run({FSAE_REPLAY_BINARY, flipped.string()}, dir_ / "cut.out");
  EXPECT_EQ(cut.code, 2);
  EXPECT_NE(cut.out.find("cycles.bin: missing"), std::string::npos) << cut.out;
}

}  // namespace
}  // namespace fsae::car
