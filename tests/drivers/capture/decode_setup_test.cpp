// fsae-decode takes a capture's recorded set-up: a legacy Xsens capture in a layout other than
// the original car's decodes (tried before the set-up was recorded: it could not), and the same
// bytes with no set-up are rejected by the default layout, which is what makes the check bite.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "config/to_toml.hpp"
#include "drivers/capture/capture_format.hpp"
#include "drivers/xsens/xsens_params.hpp"
#include "tests/drivers/xsens/xsens_test_util.hpp"
#include "tests/support/shell_run.hpp"

namespace fsae::drivers {
namespace {

std::string run(const std::string& command) {
  return fsae::test::shell_run_blocking(command).output;
}

class DecodeSetup : public ::testing::Test {
 protected:
  std::filesystem::path dir_ =
      std::filesystem::temp_directory_path() / ("fsae_decode_setup_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // An Euler-only legacy frame (output mode 0x0004, settings 0x00000005: NWU, sample counter).
  static xsens::test::Bytes euler_frame() {
    xsens::test::Bytes p;
    for (const float v : {1.5F, -2.0F, 90.0F}) xsens::test::put_f32(p, v);
    xsens::test::put16(p, 3);
    return xsens::test::frame(0x32, p);
  }
  void write_capture(const std::filesystem::path& path, const std::string& setup) {
    CaptureWriter w(path, "imu", setup);
    const xsens::test::Bytes f = euler_frame();
    ASSERT_TRUE(w.append(1000, f));
  }
};

TEST_F(DecodeSetup, LegacyLayoutFromTheCaptureHeader) {
  xsens::XsensParams p = xsens::xsens_params().defaults();
  p.mode = "legacy";
  p.legacy_output_mode = 0x0004;
  p.legacy_output_settings = 0x00000005;
  const auto with = dir_ / "with.cap";
  write_capture(with, config::to_toml(xsens::xsens_params(), p));
  const std::string out = run(std::string(FSAE_DECODE_BIN) + " xsens " + with.string());
  EXPECT_NE(out.find("\"euler_deg\":[1.5,-2.0,90.0]"), std::string::npos) << out;
  EXPECT_NE(out.find("\"frame\":\"nwu\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"capture_version\":2"), std::string::npos) << out;

  const auto without = dir_ / "without.cap";
  write_capture(without, "");
  const std::string bare = run(std::string(FSAE_DECODE_BIN) + " xsens " + without.string());
  EXPECT_EQ(bare.find("euler_deg"), std::string::npos) << bare;
}

TEST_F(DecodeSetup, ABadSetUpIsNamedAndNothingIsDecoded) {
  const auto bad = dir_ / "bad.cap";
  write_capture(bad, "[drivers.xsens]\nlegacy_output_mode = \"six\"\n");
  const std::string out =
      run(std::string(FSAE_DECODE_BIN) + " xsens " + bad.string() + " 2>&1; echo exit=$?");
  EXPECT_NE(out.find("legacy_output_mode"), std::string::npos) << out;
  EXPECT_NE(out.find("set-up in the capture header"), std::string::npos) << out;
  EXPECT_NE(out.find("exit=1"), std::string::npos) << out;
  EXPECT_EQ(out.find("euler_deg"), std::string::npos) << out;
}

}  // namespace
}  // namespace fsae::drivers
