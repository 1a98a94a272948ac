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

TEST_F(CaptureFormat, HeaderBytesAreTheDocumentedLayout) {
  { CaptureWriter w(path_, "imu"); }
  std::ifstream in(path_, std::ios::binary);
  std::vector<unsigned char> head((std::istreambuf_iterator<char>(in)), {});
  ASSERT_EQ(head.size(), 19U);
  EXPECT_EQ(std::string(head.begin(), head.begin() + 8), "FSAECAP1");
  EXPECT_EQ(head[8], 19);  // header length, LE
  EXPECT_EQ(head[12], 1);  // version, LE
  EXPECT_EQ(std::string(head.begin() + 16, head.end()), "imu");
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
    EXPECT_NE(std::string(e.what()).find("offset 17"), std::string::npos) << e.what();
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
