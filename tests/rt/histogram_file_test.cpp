#include "rt/histogram_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fsae::rt {
namespace {

class HistogramFile : public ::testing::Test {
 protected:
  std::filesystem::path path_ =
      std::filesystem::temp_directory_path() / ("fsae_hist_" + std::to_string(getpid()) + ".txt");
  void TearDown() override { std::filesystem::remove(path_); }
  void write(const std::string& text) { std::ofstream(path_) << text; }
};

TEST_F(HistogramFile, RoundTripKeepsBucketsAndExtremes) {
  LatencyHistogram h(100);
  h.record_ns(3'200);
  h.record_ns(3'900);
  h.record_ns(42'000);
  h.record_ns(150'000);  // overflow
  write(format_histogram_file(h));
  LatencyHistogram back(100);
  read_histogram_file(path_, back);
  EXPECT_EQ(back.count(), 4U);
  EXPECT_EQ(back.buckets()[3], 2U);
  EXPECT_EQ(back.buckets()[42], 1U);
  EXPECT_EQ(back.overflows(), 1U);
  EXPECT_DOUBLE_EQ(back.summary().max_us, 150.0);
  EXPECT_DOUBLE_EQ(back.summary().min_us, 3.0);
}

TEST_F(HistogramFile, ReadsCyclictestHistfile) {
  // The layout cyclictest 2.4 writes with -t1 -h N --histfile (seen on this machine).
  write(
      "# Histogram\n000000 000000\n000010 000005\n000011 000003\n000068 000001\n# Histogram\n"
      "# Total: 000000010\n# Min Latencies: 00010\n# Avg Latencies: 00016\n"
      "# Max Latencies: 00068\n# Histogram Overflows: 00001\n"
      "# Histogram Overflow at cycle number:\n# Thread 0:\n");
  LatencyHistogram h(1000);
  read_histogram_file(path_, h);
  EXPECT_EQ(h.count(), 10U);
  EXPECT_EQ(h.overflows(), 1U);
  EXPECT_DOUBLE_EQ(h.summary().min_us, 10.0);
  EXPECT_DOUBLE_EQ(h.summary().max_us, 68.0);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.5), 10.0);
}

TEST_F(HistogramFile, PoolsSeveralFiles) {
  write("5 10\n# Max Latencies: 5\n# Min Latencies: 5\n");
  LatencyHistogram h(100);
  read_histogram_file(path_, h);
  write("7 30\n# Max Latencies: 7\n# Min Latencies: 7\n");
  read_histogram_file(path_, h);
  EXPECT_EQ(h.count(), 40U);
  EXPECT_DOUBLE_EQ(h.percentile_us(0.5), 7.0);
  EXPECT_DOUBLE_EQ(h.summary().min_us, 5.0);
}

TEST_F(HistogramFile, MalformedLineNamesFileAndLine) {
  write("# Histogram\n1 2\nbogus\n");
  LatencyHistogram h(100);
  try {
    read_histogram_file(path_, h);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path_.string() + ":3:"), std::string::npos) << e.what();
  }
  EXPECT_EQ(h.count(), 0U) << "a bad file must not add part of its samples";
}

TEST_F(HistogramFile, RejectsSeveralThreadColumns) {
  write("1 2 3\n");
  LatencyHistogram h(100);
  EXPECT_THROW(read_histogram_file(path_, h), std::runtime_error);
}

TEST_F(HistogramFile, MissingFileIsAnError) {
  LatencyHistogram h(100);
  EXPECT_THROW(read_histogram_file(path_ / "nope", h), std::runtime_error);
}

}  // namespace
}  // namespace fsae::rt
