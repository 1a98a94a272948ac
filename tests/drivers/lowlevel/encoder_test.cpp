// Command lines checked byte for byte against what the firmware's parser expects
// (research/original-system.md §2.4); every range edge just inside and just outside.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>

#include "drivers/lowlevel/lowlevel_encoder.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::drivers::lowlevel {
namespace {

std::string text(const std::array<char, 32>& buf, const EncodeResult& r) {
  return std::string(buf.data(), r.size);
}

TEST(LowLevelEncoder, SteerLines) {
  std::array<char, 32> buf{};
  for (const auto& [steer, expected] : {std::pair{-45, "S-45\n"},
                                        {0, "S0\n"},
                                        {127, "S127\n"},
                                        {-128, "S-128\n"},
                                        {1, "S1\n"},
                                        {-1, "S-1\n"}}) {
    const EncodeResult r = encode_steer(steer, buf);
    ASSERT_TRUE(r.ok()) << steer;
    EXPECT_EQ(text(buf, r), expected);
  }
}

TEST(LowLevelEncoder, SteerOutOfRangeIsRejectedAndNothingWritten) {
  std::array<char, 32> buf{};
  buf.fill('x');
  for (int steer : {-129, 128, -100000, 100000}) {
    const EncodeResult r = encode_steer(steer, buf);
    EXPECT_EQ(r.error, EncodeError::steer_out_of_range) << steer;
    EXPECT_EQ(r.size, 0U);
  }
  EXPECT_EQ(buf[0], 'x');
  EXPECT_STREQ(to_string(EncodeError::steer_out_of_range), "steer_cmd out of range [-128, 127]");
}

TEST(LowLevelEncoder, DriveSendsBrakeLineFirstAndNeverBoth) {
  std::array<char, 32> buf{};
  auto drive = [&](int throttle, int brake) {
    const EncodeResult r = encode_drive(throttle, brake, buf);
    return r.ok() ? text(buf, r) : std::string("error: ") + to_string(r.error);
  };
  EXPECT_EQ(drive(0, 0), "B0\nA0\n");
  EXPECT_EQ(drive(1, 0), "B0\nA1\n");
  EXPECT_EQ(drive(255, 0), "B0\nA255\n");
  EXPECT_EQ(drive(0, 1), "B1\nA0\n");
  EXPECT_EQ(drive(0, 255), "B255\nA0\n");
  EXPECT_EQ(drive(256, 0), "error: throttle_cmd out of range [0, 255]");
  EXPECT_EQ(drive(-1, 0), "error: throttle_cmd out of range [0, 255]");
  EXPECT_EQ(drive(0, 256), "error: brake_cmd out of range [0, 255]");
  EXPECT_EQ(drive(0, -1), "error: brake_cmd out of range [0, 255]");
  EXPECT_EQ(drive(1, 1), "error: throttle_cmd and brake_cmd both non-zero");
}

TEST(LowLevelEncoder, ResetIsAWholeLine) {
  std::array<char, 32> buf{};
  const EncodeResult r = encode_reset(buf);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(text(buf, r), "R0\n");
}

TEST(LowLevelEncoder, FrameIsAllOrNothing) {
  std::array<char, 32> buf{};
  EncodeResult r = encode_frame({-128, 0, 255}, buf);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(text(buf, r), "S-128\nB255\nA0\n");
  EXPECT_LE(r.size, kMaxFrameBytes);
  r = encode_frame({127, 255, 0}, buf);
  EXPECT_EQ(text(buf, r), "S127\nB0\nA255\n");
  buf.fill('x');
  EXPECT_EQ(encode_frame({128, 0, 0}, buf).error, EncodeError::steer_out_of_range);
  EXPECT_EQ(encode_frame({0, 10, 10}, buf).error, EncodeError::throttle_and_brake);
  EXPECT_EQ(buf[0], 'x');
}

TEST(LowLevelEncoder, BufferTooSmallWritesNothing) {
  std::array<char, 32> buf{};
  buf.fill('x');
  EXPECT_EQ(encode_steer(-128, std::span<char>(buf.data(), 5)).error,
            EncodeError::buffer_too_small);
  EXPECT_TRUE(encode_steer(-128, std::span<char>(buf.data(), 6)).ok());
  buf.fill('x');
  EXPECT_EQ(encode_frame({-128, 0, 255}, std::span<char>(buf.data(), 13)).error,
            EncodeError::buffer_too_small);
  EXPECT_EQ(buf[0], 'x');
  EXPECT_TRUE(encode_frame({-128, 0, 255}, std::span<char>(buf.data(), 14)).ok());
}

TEST(LowLevelEncoder, EncodingAllocatesNothing) {
  ASSERT_TRUE(rt::alloc_counting_active());
  std::array<char, kMaxFrameBytes> buf{};
  const auto before = rt::thread_heap_calls();
  std::size_t total = 0;
  for (int steer = -128; steer <= 127; ++steer) {
    total += encode_frame({steer, steer > 0 ? steer : 0, steer < 0 ? -steer : 0}, buf).size;
  }
  EXPECT_EQ((rt::thread_heap_calls() - before).total(), 0U);
  EXPECT_GT(total, 0U);
}

}  // namespace
}  // namespace fsae::drivers::lowlevel
