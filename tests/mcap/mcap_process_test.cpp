// fsae-mcap on a real run directory (fsae-sim + fsae-control, tests/real_run/real_run.hpp, the
// fixture made once per CTest run): the file reads back complete through our strict reader, each
// topic holding exactly what the run directory holds (every capture record, cycle and event; every
// GPS fix and lidar scan the drivers' parsers decode from the captures); bad input (no run
// directory, a truncated cycles.bin, an unwritable OUT) is named, exits 2 and leaves no OUT, no
// temp file and a previous OUT as it was; a run cut short exports its whole records when allowed.
// Prints MB/s and the size against the run directory's.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "car/mcap/mcap_reader.hpp"
#include "car/mcap/run_export.hpp"
#include "car/replay/replay_streams.hpp"
#include "car/run/run_files.hpp"
#include "drivers/capture/capture_format.hpp"
#include "msg/cycle_record.hpp"
#include "tests/mcap/cut_checks.hpp"
#include "tests/real_run/real_run.hpp"
#include "tests/safety/processes.hpp"

namespace fsae::mcap {
namespace {

namespace fs = std::filesystem;
using fsae::test::read_all;
using fsae::test::run_command;

class McapProcess : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work_ = fs::temp_directory_path() / ("fsae-mcap-test-" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_);
    run_ = std::make_unique<fsae::test::RealRun>(fsae::test::shared_real_run(work_ / "own-run"));
  }
  static void TearDownTestSuite() { fs::remove_all(work_); }
  void SetUp() override { ASSERT_TRUE(run_->error.empty()) << run_->error; }

  struct Exit {
    int code;
    std::string out;
  };
  static Exit mcap(std::vector<std::string> args) {
    args.insert(args.begin(), FSAE_MCAP_BINARY);
    const int code = run_command(args, work_ / "mcap.out");
    return {code, read_all(work_ / "mcap.out")};
  }
  // Nothing but the files named: no OUT, no temp file left beside it.
  static std::vector<std::string> files_in(const fs::path& dir) {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

  static fs::path work_;
  static std::unique_ptr<fsae::test::RealRun> run_;
};
fs::path McapProcess::work_;
std::unique_ptr<fsae::test::RealRun> McapProcess::run_;

TEST_F(McapProcess, EveryRecordOfARealRunIsInTheFileOnItsTopic) {
  const fs::path out = work_ / "out.mcap";
  const Exit e = mcap({run_->run_dir.string(), out.string(), "--json"});
  ASSERT_EQ(e.code, 0) << e.out;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  const ReadResult r = read_mcap(out);
  ASSERT_TRUE(r.complete) << r.cut_short;
  EXPECT_EQ(r.messages, j["messages"].get<std::uint64_t>());
  EXPECT_EQ(r.chunks, j["chunks"].get<std::uint64_t>());
  EXPECT_GT(r.chunks, 3U) << "1 MiB chunks of a ~10 s run";
  std::map<std::string, std::uint64_t> by_topic;
  for (const auto& [id, ch] : r.channels) {
    const auto n = r.channel_messages.find(id);
    by_topic[ch.topic] = n == r.channel_messages.end() ? 0 : n->second;
  }
  for (const auto& [topic, n] : j["topics"].items()) EXPECT_EQ(by_topic[topic], n) << topic;

  // Counted here from the run directory, independently of the exporter.
  const fs::path dir = run_->run_dir;
  for (const char* d : {"gps", "imu", "lidar", "lowlevel"}) {
    const drivers::CaptureSummary s = drivers::read_capture(
        dir / "captures" / (std::string(d) + ".cap"), [](std::int64_t, auto) {});
    EXPECT_EQ(by_topic[std::string("/raw/") + d], s.records) << d;
    EXPECT_GT(s.records, 10U) << d;
  }
  const car::CycleLog cycles = car::read_cycle_log(dir / "cycles.bin");
  const car::EventLog events = car::read_event_log(dir / "events.bin");
  EXPECT_EQ(by_topic["/cycle"], cycles.cycles.size());
  EXPECT_EQ(by_topic["/estimate/pose"], cycles.cycles.size());
  EXPECT_EQ(by_topic["/tf"], cycles.cycles.size() + 1) << "car in run_enu each cycle, lidar once";
  EXPECT_GT(by_topic["/estimate/fix"], cycles.cycles.size() / 2) << "from the first fix on";
  EXPECT_LE(by_topic["/estimate/fix"], cycles.cycles.size());
  EXPECT_EQ(by_topic["/events"], events.events.size());
  EXPECT_GE(by_topic["/map"], 1U) << "the map loaded is offered";
  std::unique_ptr<car::ReplayStreams> s = car::open_replay_streams(dir);
  std::uint64_t fixes = 0, scans = 0;
  while (s->gps->pump()) {
  }
  for (const auto& epoch : s->to.gps.items) fixes += epoch.has_position ? 1 : 0;
  while (s->lidar->pump()) {
    scans += s->to.scans.items.size();
    s->to.scans.items.clear();
  }
  EXPECT_EQ(by_topic["/gps/fix"], fixes);
  EXPECT_GT(fixes, 20U);
  EXPECT_EQ(by_topic["/lidar/points"], scans);
  EXPECT_GT(scans, 20U);
  EXPECT_EQ(j["datum_known"], true);
  EXPECT_EQ(r.metadata.at("run").at("config.toml"), read_all(dir / "config.toml"));

  std::printf(
      "fsae-mcap: %.2f MB written at %.1f MB/s, %.2fx the run directory's %.2f MB "
      "(%llu messages, %llu chunks)\n",
      j["bytes"].get<double>() * 1e-6, j["mb_per_s"].get<double>(), j["size_ratio"].get<double>(),
      j["run_dir_bytes"].get<double>() * 1e-6, static_cast<unsigned long long>(r.messages),
      static_cast<unsigned long long>(r.chunks));
  // The check subcommand reads it too.
  const Exit c = mcap({"check", out.string()});
  EXPECT_EQ(c.code, 0) << c.out;
}

TEST_F(McapProcess, BadInputIsNamedAndLeavesNoOutAndAPreviousOutAsItWas) {
  const fs::path out_dir = work_ / "bad-out";
  fs::create_directories(out_dir);
  const fs::path out = out_dir / "out.mcap";

  Exit e = mcap({(work_ / "no-such-run").string(), out.string()});
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.out.find("no-such-run: no such directory"), std::string::npos) << e.out;
  e = mcap({work_.string(), out.string()});  // a directory, not a run
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.out.find("no config.toml (not an fsae-control run directory)"), std::string::npos)
      << e.out;
  EXPECT_EQ(files_in(out_dir), std::vector<std::string>{});

  // cycles.bin cut inside its last record, as a power loss leaves it; a previous OUT stays.
  const fs::path cut = work_ / "cut-run";
  fs::remove_all(cut);
  fs::copy(run_->run_dir, cut, fs::copy_options::recursive);
  const std::uintmax_t whole = fs::file_size(cut / "cycles.bin");
  fs::resize_file(cut / "cycles.bin", whole - 100);
  std::ofstream(out) << "previous";
  e = mcap({cut.string(), out.string()});
  EXPECT_EQ(e.code, 2);
  const std::string part = std::to_string(sizeof(msg::CycleRecord) - 100);
  EXPECT_NE(e.out.find("cycles.bin: ends inside a record (" + part + " bytes of a part record)"),
            std::string::npos)
      << e.out;
  EXPECT_NE(e.out.find("tools.mcap.allow_partial=true"), std::string::npos) << e.out;
  EXPECT_EQ(files_in(out_dir), std::vector<std::string>{"out.mcap"}) << "no temp file left";
  EXPECT_EQ(read_all(out), "previous");
  // Allowed, its whole records are exported and the file is complete.
  e = mcap({cut.string(), out.string(), "--set", "tools.mcap.allow_partial=true", "--json"});
  ASSERT_EQ(e.code, 0) << e.out;
  const nlohmann::json j = nlohmann::json::parse(e.out);
  EXPECT_EQ(j["cycles"].get<std::uint64_t>(), (whole - 100 - 16) / sizeof(msg::CycleRecord));
  EXPECT_EQ(j["cut_short"].size(), 1U);
  EXPECT_TRUE(read_mcap(out).complete);

  // events.bin without even its header (a killed fsae-control had flushed nothing): named;
  // allowed, the log is empty and the rest exported.
  fs::resize_file(cut / "events.bin", 0);
  e = mcap({cut.string(), (out_dir / "other.mcap").string()});
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.out.find("events.bin: 0 bytes, shorter than its 16-byte header"), std::string::npos)
      << e.out;
  e = mcap({cut.string(), (out_dir / "other.mcap").string(), "--set",
            "tools.mcap.allow_partial=true", "--json"});
  ASSERT_EQ(e.code, 0) << e.out;
  EXPECT_EQ(nlohmann::json::parse(e.out)["events"], 0);
  fs::remove(out_dir / "other.mcap");

  // An OUT that cannot be written: its directory is a file.
  e = mcap({run_->run_dir.string(), (out / "x.mcap").string()});
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.out.find("out.mcap/x.mcap."), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("cannot create"), std::string::npos) << e.out;
  // A capture gone: named.
  fs::remove(cut / "captures" / "imu.cap");
  e = mcap(
      {cut.string(), (out_dir / "other.mcap").string(), "--set", "tools.mcap.allow_partial=true"});
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.out.find("imu.cap: missing"), std::string::npos) << e.out;
  EXPECT_EQ(files_in(out_dir), std::vector<std::string>{"out.mcap"});
  // A chunk size out of its declared range: named with the range.
  e = mcap({run_->run_dir.string(), (out_dir / "other.mcap").string(), "--set",
            "tools.mcap.chunk_kib=0"});
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.out.find("chunk_kib"), std::string::npos) << e.out;
}

// What a writer killed mid-run leaves: the temp file as it stood after each chunk's flush (a
// copy taken then), and cut again inside the next chunk; each reads as its complete chunks.
TEST_F(McapProcess, AKilledExportLeavesATempFileReadableUpToItsLastChunk) {
  const fs::path out = work_ / "killed.mcap";
  ExportParams p{};
  p.chunk_kib = 64;  // several chunks even from a short run
  p.allow_partial = false;
  std::vector<ChunkInfo> chunks;
  std::vector<fs::path> snapshots;
  fs::path temp;
  const ExportResult r = export_run(run_->run_dir, out, p, [&](const ChunkInfo& c) {
    chunks.push_back(c);
    temp =
        out.parent_path() / (out.filename().string() + "." + std::to_string(::getpid()) + ".tmp");
    if (chunks.size() <= 3) {
      snapshots.push_back(work_ / ("killed-" + std::to_string(chunks.size())));
      fs::copy_file(temp, snapshots.back(), fs::copy_options::overwrite_existing);
    }
  });
  ASSERT_GT(chunks.size(), 4U);
  EXPECT_FALSE(fs::exists(temp)) << "renamed over OUT";
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    test::expect_reads_as_first_chunks(snapshots[k], out, work_ / "killed-cut", chunks, k,
                                       {chunks[k + 1].length / 2});
  }
  EXPECT_EQ(read_mcap(out).messages, r.totals.messages);
}

// A real kill: fsae-mcap as a process, SIGKILLed once its temp file has grown past 1 MB
// chunks. Wherever the kill lands, the temp file reads (no error) as the first k chunks of the
// same export run to the end (16 KiB chunks: the same chunking every time), and OUT is absent.
TEST_F(McapProcess, AFsaeMcapKilledMidRunLeavesItsCompleteChunksReadable) {
  ExportParams p{};
  p.chunk_kib = 16;
  p.allow_partial = false;
  std::vector<ChunkInfo> chunks;
  (void)export_run(run_->run_dir, work_ / "whole.mcap", p,
                   [&](const ChunkInfo& c) { chunks.push_back(c); });
  ASSERT_GT(chunks.size(), 20U);
  const fs::path out = work_ / "sigkill.mcap";
  fs::remove(out);
  safety::test::Child child = safety::test::spawn(
      {FSAE_MCAP_BINARY, run_->run_dir.string(), out.string(), "--set", "tools.mcap.chunk_kib=16"},
      (work_ / "sigkill.log").string());
  const fs::path temp = work_ / ("sigkill.mcap." + std::to_string(child.pid) + ".tmp");
  const auto grown = [&] {
    std::error_code ec;
    const std::uintmax_t n = fs::file_size(temp, ec);    // (uintmax_t)-1 while it is not there
    return (!ec && n > 1024 * 1024) || fs::exists(out);  // ~a fifth of the file
  };
  ASSERT_TRUE(safety::test::wait_until(grown, std::chrono::seconds(30 * fsae::test::kSlow)));
  child.kill_and_reap();
  if (fs::exists(out))
    GTEST_SKIP() << "the export finished before the kill (" << read_all(work_ / "sigkill.log")
                 << ")";
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(temp)) << read_all(work_ / "sigkill.log");
  const ReadResult r = read_mcap(temp);
  EXPECT_FALSE(r.complete);
  ASSERT_GE(r.chunks, 1U) << r.cut_short;
  ASSERT_LT(r.chunks, chunks.size());
  EXPECT_EQ(r.messages, test::messages_in_first(chunks, r.chunks))
      << "killed after " << r.chunks << " chunks: " << r.cut_short;
  std::printf("killed after %llu of %zu chunks: %llu messages readable\n",
              static_cast<unsigned long long>(r.chunks), chunks.size(),
              static_cast<unsigned long long>(r.messages));
}

}  // namespace
}  // namespace fsae::mcap
