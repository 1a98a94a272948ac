#include "drivers/capture/capture_format.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace fsae::drivers {
namespace {

class CaptureFormat : public ::testing::Test {
 protected:
  std::filesystem::path path_ = std::filesystem::temp_directory_path() /
                                ("fsae_capture_" + std::to_string(getpid()) + ".cap");
  void TearDown() override { std::filesystem::remove(path_); }
};

std::vector<std::uint8_t> bytes(const std::string& s) {
  return {s.begin(), s.end()};
}

TEST_F(CaptureFormat, RoundTripKeepsTimesBytesAndOrder) {
  {
    CaptureWriter w(path_, "gps");
    ASSERT_TRUE(w.append(1'000, bytes("$GPRMC,")));
    ASSERT_TRUE(w.append(2'500, bytes("123*00\r\n")));
    ASSERT_TRUE(w.append(9'000, {}));
  }
  std::vector<std::pair<std::int64_t, std::string>> seen;
  const CaptureSummary s =
      read_capture(path_, [&](std::int64_t t, std::span<const std::uint8_t> b) {
        seen.emplace_back(t, std::string(b.begin(), b.end()));
      });
  EXPECT_EQ(s.device_name, "gps");
  EXPECT_EQ(s.records, 3U);
  EXPECT_EQ(s.bytes, 15U);
  EXPECT_FALSE(s.truncated);
  ASSERT_EQ(seen.size(), 3U);
  EXPECT_EQ(seen[0], (std::pair<std::int64_t, std::string>{1'000, "$GPRMC,"}));
  EXPECT_EQ(seen[1].first, 2'500);
  EXPECT_EQ(seen[2].second, "");
}

// An index of record offsets taken while reading leads back to each record (the console's
// lidar scrubber, operator/run_scans); a seek between records reads as a corrupt record.
TEST_F(CaptureFormat, ARecordsOffsetLeadsBackToIt) {
  {
    CaptureWriter w(path_, "lidar", "x = 1\n");
    ASSERT_TRUE(w.append(10, bytes("first")));
    ASSERT_TRUE(w.append(20, bytes("second!")));
    ASSERT_TRUE(w.append(30, bytes("third")));
  }
  CaptureReader r(path_);
  std::vector<std::uint64_t> offsets;
  std::int64_t t = 0;
  std::span<const std::uint8_t> b;
  for (std::uint64_t at = r.offset(); r.next(t, b); at = r.offset()) offsets.push_back(at);
  // 20 + "lidar" + "x = 1\n" of header, then 12 + length a record (written again here).
  ASSERT_EQ(offsets, (std::vector<std::uint64_t>{31, 31 + 12 + 5, 31 + 12 + 5 + 12 + 7}));
  r.seek_blocking(offsets[1]);
  ASSERT_TRUE(r.next(t, b));
  EXPECT_EQ(t, 20);
  EXPECT_EQ(std::string(b.begin(), b.end()), "second!");
  EXPECT_EQ(r.offset(), offsets[2]);
  r.seek_blocking(offsets[0]);
  ASSERT_TRUE(r.next(t, b));
  EXPECT_EQ(std::string(b.begin(), b.end()), "first");
  // One byte into the second record: the length read there is 0x73000000 (its length's top
  // three bytes and the 's' of its payload), impossible.
  r.seek_blocking(offsets[1] + 1);
  try {
    (void)r.next(t, b);
    FAIL() << "a seek between records read as a record";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("offset " + std::to_string(offsets[1] + 1)),
              std::string::npos)
        << e.what();
  }
}

TEST_F(CaptureFormat, HeaderBytesAreTheDocumentedLayout) {
  { CaptureWriter w(path_, "imu", "a = 1\n"); }
  std::ifstream in(path_, std::ios::binary);
  std::vector<unsigned char> head((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(head.size(), 29U);  // 20 + "imu" + "a = 1\n"
  EXPECT_EQ(std::string(head.begin(), head.begin() + 8), "FSAECAP1");
  EXPECT_EQ(head[8], 29);  // header length, LE
  EXPECT_EQ(head[12], 2);  // version, LE
  EXPECT_EQ(head[16], 3);  // name length, LE
  EXPECT_EQ(std::string(head.begin() + 20, head.begin() + 23), "imu");
  EXPECT_EQ(std::string(head.begin() + 23, head.end()), "a = 1\n");
}

TEST_F(CaptureFormat, SetUpComesBackWithTheRecords) {
  const std::string setup = "[drivers.xsens]\nmode = \"legacy\"\n";
  {
    CaptureWriter w(path_, "imu", setup);
    ASSERT_TRUE(w.append(5, bytes("xyz")));
  }
  const CaptureSummary h = read_capture_header(path_);
  EXPECT_EQ(h.device_name, "imu");
  EXPECT_EQ(h.setup_toml, setup);
  EXPECT_EQ(h.version, 2U);
  EXPECT_EQ(h.records, 0U);
  std::string got;
  const CaptureSummary s = read_capture(path_, [&](std::int64_t, std::span<const std::uint8_t> b) {
    got.assign(b.begin(), b.end());
  });
  EXPECT_EQ(s.setup_toml, setup);
  EXPECT_EQ(s.records, 1U);
  EXPECT_EQ(got, "xyz");
}

TEST_F(CaptureFormat, VersionOneCapturesStillRead) {
  {
    std::ofstream out(path_, std::ios::binary);
    const unsigned char head[19] = {'F', 'S', 'A', 'E', 'C', 'A', 'P', '1', 19, 0,
                                    0,   0,   1,   0,   0,   0,   'g', 'p', 's'};
    out.write(reinterpret_cast<const char*>(head), 19);
    const unsigned char rec[14] = {7, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 'h', 'i'};
    out.write(reinterpret_cast<const char*>(rec), 14);
  }
  std::int64_t t = 0;
  const CaptureSummary s =
      read_capture(path_, [&](std::int64_t rx, std::span<const std::uint8_t>) { t = rx; });
  EXPECT_EQ(s.version, 1U);
  EXPECT_EQ(s.device_name, "gps");
  EXPECT_EQ(s.setup_toml, "");
  EXPECT_EQ(s.records, 1U);
  EXPECT_EQ(t, 7);
}

TEST_F(CaptureFormat, AnUnknownVersionIsNamed) {
  {
    std::ofstream out(path_, std::ios::binary);
    const unsigned char head[20] = {'F', 'S', 'A', 'E', 'C', 'A', 'P', '1', 20, 0,
                                    0,   0,   9,   0,   0,   0,   0,   0,   0,  0};
    out.write(reinterpret_cast<const char*>(head), 20);
  }
  try {
    (void)read_capture_header(path_);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("capture version 9"), std::string::npos) << e.what();
  }
}

TEST_F(CaptureFormat, FileCutInsideARecordStopsAtTheLastWholeOne) {
  {
    CaptureWriter w(path_, "gps");
    ASSERT_TRUE(w.append(1, bytes("abc")));
    ASSERT_TRUE(w.append(2, bytes("defgh")));
  }
  std::filesystem::resize_file(path_, std::filesystem::file_size(path_) - 2);
  int records = 0;
  const CaptureSummary s =
      read_capture(path_, [&](std::int64_t, std::span<const std::uint8_t>) { ++records; });
  EXPECT_EQ(records, 1);
  EXPECT_TRUE(s.truncated);
}

TEST_F(CaptureFormat, ImpossibleRecordLengthIsAnErrorWithOffset) {
  { CaptureWriter w(path_, "x"); }
  {
    std::ofstream out(path_, std::ios::binary | std::ios::app);
    const unsigned char rec[12] = {0, 0, 0, 0, 0, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0x7F};
    out.write(reinterpret_cast<const char*>(rec), 12);
  }
  try {
    (void)read_capture(path_, [](std::int64_t, std::span<const std::uint8_t>) {});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("offset 21"), std::string::npos) << e.what();
  }
}

TEST_F(CaptureFormat, NotACaptureAndWrongVersionAreErrors) {
  std::ofstream(path_) << "$GPRMC,not a capture\r\n";
  EXPECT_THROW((void)read_capture(path_, [](std::int64_t, std::span<const std::uint8_t>) {}),
               std::runtime_error);
  EXPECT_FALSE(looks_like_capture(bytes("$GPRMC,")));
  EXPECT_TRUE(looks_like_capture(bytes("FSAECAP1....")));
}

}  // namespace
}  // namespace fsae::drivers
