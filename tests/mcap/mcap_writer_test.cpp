// The MCAP writer against our strict reader, on messages made here: every message comes back
// on its channel with its times, sequence and bytes; the counts, chunk indexes and CRCs hold;
// one flipped byte is named; a file cut at any point after a chunk reads as exactly its
// complete chunks (what a writer killed mid-run leaves); a writer that does not finish leaves
// neither OUT nor its temp file, and a previous OUT as it was; the CRC32 and base64 are the
// standard ones.
#include "car/mcap/mcap_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "car/mcap/foxglove_json.hpp"
#include "car/mcap/mcap_format.hpp"
#include "car/mcap/mcap_reader.hpp"
#include "tests/mcap/cut_checks.hpp"

namespace fsae::mcap {
namespace {

namespace fs = std::filesystem;

class McapWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fsae-mcap-writer-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // n messages alternating over two channels, message k holding k % 251 repeated k % 97 times.
  static std::vector<std::uint8_t> payload(std::size_t k) {
    return std::vector<std::uint8_t>(k % 97, static_cast<std::uint8_t>(k % 251));
  }
  WriterTotals write(const fs::path& out, std::size_t n, std::size_t chunk_bytes,
                     std::vector<ChunkInfo>* chunks = nullptr,
                     std::vector<fs::path>* snapshots = nullptr) {
    WriterOptions o;
    o.chunk_bytes = chunk_bytes;
    Writer w(out, o);
    const std::string schema = R"({"type":"object"})";
    const std::uint16_t s =
        w.add_schema("test.Thing", "jsonschema",
                     {reinterpret_cast<const std::uint8_t*>(schema.data()), schema.size()});
    const std::uint16_t a = w.add_channel(s, "/a", "json", {{"k", "v"}});
    const std::uint16_t b = w.add_channel(0, "/b", "application/octet-stream");
    (void)w.add_channel(0, "/never", "application/octet-stream");  // declared, no messages
    w.add_metadata("run", {{"config.toml", "x = 1\n"}});
    w.on_chunk = [&](const ChunkInfo& c) {
      if (chunks != nullptr) chunks->push_back(c);
      if (snapshots != nullptr) {  // what a kill right now would leave on disk
        snapshots->push_back(dir_ / ("snapshot-" + std::to_string(snapshots->size())));
        fs::copy_file(w.temp_path(), snapshots->back());
      }
    };
    for (std::size_t k = 0; k < n; ++k) {
      w.write(k % 2 == 0 ? a : b, 1000 + k * 10, 2000 + k, payload(k));
    }
    return w.finish();
  }

  fs::path dir_;
};

TEST_F(McapWriterTest, EveryMessageComesBackWithItsChannelTimesSequenceAndBytes) {
  const fs::path out = dir_ / "out.mcap";
  std::vector<ChunkInfo> chunks;
  const WriterTotals t = write(out, 1000, 4096, &chunks);
  EXPECT_EQ(t.messages, 1000U);
  EXPECT_GT(t.chunks, 5U) << "4 KiB chunks of ~60 kB of messages";
  EXPECT_EQ(t.chunks, chunks.size());
  std::size_t k = 0;
  std::uint32_t seq[3] = {0, 0, 0};
  const ReadResult r = read_mcap(out, [&](const ReadMessage& m) {
    EXPECT_EQ(m.channel_id, k % 2 == 0 ? 1 : 2) << k;
    EXPECT_EQ(m.log_time_ns, 1000 + k * 10) << k;
    EXPECT_EQ(m.publish_time_ns, 2000 + k) << k;
    EXPECT_EQ(m.sequence, seq[m.channel_id - 1]++) << "per channel, from 0";
    const std::vector<std::uint8_t> want = payload(k);
    EXPECT_TRUE(std::equal(m.data.begin(), m.data.end(), want.begin(), want.end())) << k;
    ++k;
  });
  EXPECT_TRUE(r.complete) << r.cut_short;
  EXPECT_EQ(k, 1000U);
  EXPECT_EQ(r.messages, 1000U);
  EXPECT_EQ(r.chunks, t.chunks);
  EXPECT_EQ(r.chunk_indexes, t.chunks);
  EXPECT_EQ(r.bytes, fs::file_size(out));
  EXPECT_EQ(r.bytes, t.bytes);
  ASSERT_TRUE(r.has_statistics);
  EXPECT_EQ(r.statistics.message_count, 1000U);
  EXPECT_EQ(r.statistics.start_ns, 1000U);
  EXPECT_EQ(r.statistics.end_ns, 1000U + 999 * 10);
  EXPECT_EQ(r.statistics.channel_messages.at(1), 500U);
  EXPECT_EQ(r.statistics.channel_messages.at(2), 500U);
  EXPECT_EQ(r.statistics.channel_messages.at(3), 0U) << "a channel with no messages is counted";
  EXPECT_EQ(r.statistics.metadata_count, 1U);
  EXPECT_EQ(r.summary_offsets, 5U) << "schemas, channels, statistics, metadata and chunk indexes";
  EXPECT_EQ(r.schemas.at(1).name, "test.Thing");
  EXPECT_EQ(r.channels.at(1).metadata.at("k"), "v");
  EXPECT_EQ(r.channels.at(2).schema_id, 0);
  EXPECT_EQ(r.metadata.at("run").at("config.toml"), "x = 1\n");
  for (const ChunkInfo& c : chunks) EXPECT_LE(c.start_ns, c.end_ns);
}

TEST_F(McapWriterTest, AFlippedByteAnywhereInAChunkOrTheSummaryIsNamed) {
  const fs::path out = dir_ / "out.mcap";
  std::vector<ChunkInfo> chunks;
  (void)write(out, 200, 2048, &chunks);
  const auto flipped = [&](std::uint64_t at) {
    const fs::path bad = dir_ / "bad.mcap";
    fs::copy_file(out, bad, fs::copy_options::overwrite_existing);
    std::fstream f(bad, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(at));
    char c = 0;
    f.get(c);
    f.seekp(static_cast<std::streamoff>(at));
    f.put(static_cast<char>(c ^ 0x10));
    f.close();
    try {
      (void)read_mcap(bad);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("read without complaint");
  };
  // The last byte of the second chunk's records: a message's data.
  const ChunkInfo& c = chunks[1];
  EXPECT_NE(flipped(c.start_offset + c.length - 1).find("Chunk CRC32 differs"), std::string::npos);
  // A Message Index's offset entry, just after the chunk.
  const std::string index = flipped(c.start_offset + c.length + 9 + 2 + 4 + 8);
  EXPECT_NE(index.find("Message Index"), std::string::npos) << index;
  // Inside the summary (a byte of the Statistics, between Data End and the footer).
  const std::uint64_t size = fs::file_size(out);
  const std::string summary = flipped(size - 8 - 29 - 30);
  EXPECT_NE(summary.find("differ"), std::string::npos) << summary;
}

TEST_F(McapWriterTest, AFileCutAnywhereReadsAsExactlyItsCompleteChunks) {
  const fs::path out = dir_ / "out.mcap";
  std::vector<ChunkInfo> chunks;
  std::vector<fs::path> snapshots;
  (void)write(out, 600, 3000, &chunks, &snapshots);
  ASSERT_GE(chunks.size(), 4U);
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const ChunkInfo& next = chunks[std::min(k + 1, chunks.size() - 1)];
    test::expect_reads_as_first_chunks(snapshots[k], out, dir_ / "cut.mcap", chunks, k,
                                       {1, 9, next.length / 2, next.length - 1});
  }
  EXPECT_EQ(test::messages_in_first(chunks, chunks.size()), 600U);
  EXPECT_TRUE(read_mcap(out).complete);
}

// Every prefix of a small file, from 0 bytes to one short of whole: never an error, never
// complete, and exactly the messages of the chunks wholly inside the prefix.
TEST_F(McapWriterTest, EveryPrefixOfAFileReadsAsTheChunksWhollyInsideIt) {
  const fs::path out = dir_ / "out.mcap";
  std::vector<ChunkInfo> chunks;
  (void)write(out, 60, 600, &chunks);
  ASSERT_GE(chunks.size(), 4U);
  std::ifstream in(out, std::ios::binary);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                        std::istreambuf_iterator<char>()};
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    std::uint64_t want = 0;
    for (const ChunkInfo& c : chunks) want += c.start_offset + c.length <= n ? c.messages : 0;
    const ReadResult r = read_mcap(std::span(bytes).first(n), "prefix");
    ASSERT_FALSE(r.complete) << n;
    ASSERT_EQ(r.messages, want) << "a prefix of " << n << " bytes";
    ASSERT_FALSE(r.cut_short.empty()) << n;
  }
  EXPECT_TRUE(read_mcap(bytes, "whole").complete);
}

TEST_F(McapWriterTest, AnUnfinishedWriterLeavesNoFileAndAPreviousOutAsItWas) {
  const fs::path out = dir_ / "out.mcap";
  std::ofstream(out) << "previous";
  fs::path temp;
  {
    Writer w(out, WriterOptions{});
    temp = w.temp_path();
    const std::uint16_t c = w.add_channel(0, "/x", "application/octet-stream");
    w.write(c, 1, 1, std::vector<std::uint8_t>(100, 7));
    EXPECT_TRUE(fs::exists(temp));
    EXPECT_EQ(temp.parent_path(), out.parent_path()) << "beside OUT: the rename is atomic";
  }  // as when the export throws on the way
  EXPECT_FALSE(fs::exists(temp));
  std::stringstream s;
  s << std::ifstream(out).rdbuf();
  EXPECT_EQ(s.str(), "previous");
  try {
    Writer w(dir_ / "no-such-dir" / "out.mcap", WriterOptions{});
    FAIL() << "wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-dir/out.mcap."), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos);
  }
  WriterOptions zero;
  zero.chunk_bytes = 0;
  EXPECT_THROW(Writer(out, zero), std::invalid_argument);
}

TEST(McapFormat, Crc32AndBase64AreTheStandardOnes) {
  const std::string check = "123456789";  // the CRC-32/ISO-HDLC check value (zlib's crc32)
  const std::span<const std::uint8_t> b(reinterpret_cast<const std::uint8_t*>(check.data()),
                                        check.size());
  EXPECT_EQ(crc32(0, b), 0xCBF43926U);
  EXPECT_EQ(crc32(crc32(0, b.first(4)), b.subspan(4)), 0xCBF43926U) << "continued";
  EXPECT_EQ(crc32(0, {}), 0U);
  const auto text = [](const std::string& s) {
    return base64({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
  };
  // RFC 4648 section 10's test vectors.
  EXPECT_EQ(text(""), "");
  EXPECT_EQ(text("f"), "Zg==");
  EXPECT_EQ(text("fo"), "Zm8=");
  EXPECT_EQ(text("foo"), "Zm9v");
  EXPECT_EQ(text("foob"), "Zm9vYg==");
  EXPECT_EQ(text("fooba"), "Zm9vYmE=");
  EXPECT_EQ(text("foobar"), "Zm9vYmFy");
}

}  // namespace
}  // namespace fsae::mcap
