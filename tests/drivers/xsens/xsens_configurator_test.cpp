// The configuration state machine against a scripted device, with timelines written out.
#include "drivers/xsens/xsens_configurator.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "drivers/xsens/xsens_params.hpp"
#include "tests/drivers/xsens/xsens_test_util.hpp"

namespace fsae::drivers::xsens {
namespace {

using test::Bytes;
constexpr std::int64_t kMs = 1'000'000;

// A reply as the reader would pass it on: framed, then parsed.
XsensReply reply(std::uint8_t mid, const Bytes& payload = {}) {
  XsensParser parser;
  const auto replies = test::only<XsensReply>(test::parse_all(parser, test::frame(mid, payload)));
  EXPECT_EQ(replies.size(), 1U);
  return replies.empty() ? XsensReply{} : replies[0];
}

Bytes sent(const std::optional<TxFrame>& f) {
  if (!f) return {};
  return Bytes(f->bytes.begin(), f->bytes.begin() + f->size);
}

std::uint8_t sent_mid(const std::optional<TxFrame>& f) {
  return f ? f->bytes[2] : 0xEE;
}

XsensParams default_params() {
  return xsens_params().defaults();
}

XsensConfigurator legacy_configurator(double timeout_s = 0.5, int attempts = 2) {
  XsensParams p = default_params();
  p.reply_timeout_s = timeout_s;
  p.attempts = attempts;
  return XsensConfigurator(make_device_setup(p), make_timing(p));
}

// Drives the configurator through its steps, acknowledging each, up to `stop_before`.
void ack_until(XsensConfigurator& c, std::uint8_t stop_before, std::int64_t now) {
  for (int guard = 0; guard < 10; ++guard) {
    const auto f = c.poll(now);
    ASSERT_TRUE(f.has_value());
    if (f->mid == stop_before) return;
    if (f->mid == mid::kReqDid) {
      c.on_reply(reply(mid::kDeviceId, {0x00, 0x30, 0x12, 0x34}), now);
    } else {
      c.on_reply(reply(mid::ack(f->mid)), now);
    }
  }
  FAIL() << "never reached MID " << int{stop_before};
}

// Acknowledges every request until the configurator is done.
void run_to_done(XsensConfigurator& c, std::int64_t now) {
  for (int guard = 0; guard < 10 && !c.done(); ++guard) {
    const auto f = c.poll(now);
    ASSERT_TRUE(f.has_value());
    c.on_reply(
        f->mid == mid::kReqDid ? reply(mid::kDeviceId, {0, 0, 0, 1}) : reply(mid::ack(f->mid)),
        now);
  }
  EXPECT_TRUE(c.done());
}

TEST(XsensConfigurator, LegacyHappyPathSendsTheOriginalCarsSequence) {
  XsensConfigurator c = legacy_configurator();
  EXPECT_FALSE(c.poll(0).has_value()) << "idle until started";
  c.start(0);
  EXPECT_EQ(sent(c.poll(0)), (Bytes{0xFA, 0xFF, 0x30, 0x00, 0xD1}));
  EXPECT_FALSE(c.poll(1).has_value()) << "one outstanding request at a time";
  EXPECT_EQ(c.deadline_ns(), 500 * kMs);
  c.on_reply(reply(0x31), 2);
  EXPECT_EQ(sent(c.poll(2)), (Bytes{0xFA, 0xFF, 0x00, 0x00, 0x01}));
  c.on_reply(reply(0x01, {0x00, 0x30, 0x12, 0x34}), 3);
  EXPECT_EQ(c.device_id(), 0x00301234U);
  EXPECT_EQ(sent(c.poll(3)), (Bytes{0xFA, 0xFF, 0xD0, 0x02, 0x00, 0x06, 0x29}));
  c.on_reply(reply(0xD1), 4);
  EXPECT_EQ(sent(c.poll(4)), (Bytes{0xFA, 0xFF, 0xD2, 0x04, 0x80, 0x00, 0x00, 0x49, 0x62}));
  c.on_reply(reply(0xD3), 5);
  EXPECT_EQ(sent(c.poll(5)), (Bytes{0xFA, 0xFF, 0x04, 0x02, 0x04, 0x80, 0x77}));
  c.on_reply(reply(0x05), 6);
  EXPECT_EQ(sent(c.poll(6)), (Bytes{0xFA, 0xFF, 0x10, 0x00, 0xF1}));
  EXPECT_FALSE(c.done());
  c.on_reply(reply(0x11), 7);
  EXPECT_TRUE(c.done());
  EXPECT_FALSE(c.poll(8).has_value());
  EXPECT_TRUE(c.error().empty());
  EXPECT_EQ(c.retries(), 0U);
}

XsensParams mtdata2_params() {
  XsensParams p = default_params();
  p.mode = "mtdata2";
  return p;
}

TEST(XsensConfigurator, MtData2HappyPathComparesTheEcho) {
  const XsensParams p = mtdata2_params();
  const XsensDeviceSetup setup = make_device_setup(p);
  ASSERT_EQ(setup.output_count, 6U);
  XsensConfigurator c(setup, make_timing(p));
  c.start(0);
  ack_until(c, mid::kSetOutputConfiguration, 0);
  // The request as §2.7 lists it, quaternion in NED (0x2014), float32, 100 Hz.
  const Bytes asked{0x10, 0x20, 0xFF, 0xFF, 0x10, 0x60, 0xFF, 0xFF, 0x20, 0x14, 0x00, 0x64,
                    0x40, 0x20, 0x00, 0x64, 0x80, 0x20, 0x00, 0x64, 0xE0, 0x20, 0xFF, 0xFF};
  Bytes echo = asked;
  echo[2] = echo[3] = 0x00;  // some firmware echoes 0 for "every packet"
  c.on_reply(reply(0xC1, echo), 1);
  EXPECT_EQ(sent_mid(c.poll(1)), mid::kGoToMeasurement);
  c.on_reply(reply(0x11), 2);
  EXPECT_TRUE(c.done());
}

TEST(XsensConfigurator, SetOutputConfigurationFrameMatchesTheSetup) {
  XsensParams p = mtdata2_params();
  p.mtdata2_orientation = "matrix";
  p.mtdata2_precision = "float64";
  p.mtdata2_frame = "enu";
  p.mtdata2_free_accel = true;
  p.mtdata2_mag = true;
  p.rate_hz = 200;
  const XsensDeviceSetup s = make_device_setup(p);
  ASSERT_EQ(s.output_count, 8U);
  EXPECT_EQ(s.outputs[2], (OutputRequest{0x2023, 200}));
  EXPECT_EQ(s.outputs[3], (OutputRequest{0x4023, 200}));
  EXPECT_EQ(s.outputs[4], (OutputRequest{0x8023, 200}));
  EXPECT_EQ(s.outputs[5], (OutputRequest{0x4033, 200}));
  EXPECT_EQ(s.outputs[6], (OutputRequest{0xC023, 200}));
  EXPECT_EQ(s.outputs[7], (OutputRequest{0xE020, 0xFFFF}));
}

TEST(XsensConfigurator, WrongEchoFailsNamingTheEntry) {
  XsensConfigurator c(make_device_setup(mtdata2_params()), make_timing(mtdata2_params()));
  c.start(0);
  ack_until(c, mid::kSetOutputConfiguration, 0);
  Bytes echo{0x10, 0x20, 0xFF, 0xFF, 0x10, 0x60, 0xFF, 0xFF, 0x20, 0x14, 0x00, 0x32,
             0x40, 0x20, 0x00, 0x64, 0x80, 0x20, 0x00, 0x64, 0xE0, 0x20, 0xFF, 0xFF};
  c.on_reply(reply(0xC1, echo), 1);
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.error(),
            "xsens: SetOutputConfiguration echo differs at entry 2: asked 0x2014 at 100 Hz, "
            "device set 0x2014 at 50 Hz");
  EXPECT_FALSE(c.poll(2).has_value());
}

TEST(XsensConfigurator, ShortEchoFails) {
  XsensConfigurator c(make_device_setup(mtdata2_params()), make_timing(mtdata2_params()));
  c.start(0);
  ack_until(c, mid::kSetOutputConfiguration, 0);
  c.on_reply(reply(0xC1, {0x10, 0x20, 0xFF, 0xFF}), 1);
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.error(), "xsens: SetOutputConfiguration echo has 1 entries, asked for 6");
}

TEST(XsensConfigurator, ErrorReplyIsDecoded) {
  XsensConfigurator c = legacy_configurator();
  c.start(0);
  ack_until(c, mid::kSetOutputSettings, 0);
  c.on_reply(reply(0x42, {33}), 1);
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.error(), "xsens: SetOutputSettings refused: error 33 (invalid parameter)");
}

TEST(XsensConfigurator, Error4OnSetOutputConfigurationHintsAtALegacyDevice) {
  XsensConfigurator c(make_device_setup(mtdata2_params()), make_timing(mtdata2_params()));
  c.start(0);
  ack_until(c, mid::kSetOutputConfiguration, 0);
  c.on_reply(reply(0x42, {4}), 1);
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.error(),
            "xsens: SetOutputConfiguration refused: error 4 (invalid or unimplemented message); "
            "a legacy (Mark III) device? set drivers.xsens.mode = \"legacy\"");
}

TEST(XsensConfigurator, TimeoutRetriesThenFailsAtTheBoundaries) {
  XsensConfigurator c = legacy_configurator(0.5, 2);
  c.start(0);
  ack_until(c, mid::kSetOutputSettings, 0);  // sent at t = 0
  const std::int64_t timeout = 500 * kMs;    // drivers.xsens.reply_timeout_s, written again
  EXPECT_FALSE(c.poll(timeout - 1).has_value());
  EXPECT_EQ(sent_mid(c.poll(timeout)), mid::kSetOutputSettings) << "second attempt";
  EXPECT_EQ(c.retries(), 1U);
  EXPECT_EQ(c.deadline_ns(), 2 * timeout);
  EXPECT_FALSE(c.poll(2 * timeout - 1).has_value());
  EXPECT_FALSE(c.failed());
  EXPECT_FALSE(c.poll(2 * timeout).has_value());
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.error(), "xsens: no reply to SetOutputSettings within 0.5 s (2 attempts)");
}

TEST(XsensConfigurator, ReplyJustBeforeTheTimeoutIsTaken) {
  XsensConfigurator c = legacy_configurator(0.5, 1);
  c.start(0);
  EXPECT_EQ(sent_mid(c.poll(0)), mid::kGoToConfig);
  c.on_reply(reply(0x31), 500 * kMs - 1);
  EXPECT_EQ(sent_mid(c.poll(500 * kMs - 1)), mid::kReqDid);
  EXPECT_FALSE(c.failed());
}

TEST(XsensConfigurator, SingleAttemptFailsAtOnceAndSaysSo) {
  XsensConfigurator c = legacy_configurator(0.25, 1);
  c.start(0);
  EXPECT_EQ(sent_mid(c.poll(0)), mid::kGoToConfig);
  EXPECT_FALSE(c.poll(250 * kMs).has_value());
  EXPECT_EQ(c.error(), "xsens: no reply to GoToConfig within 0.25 s (1 attempt)");
}

TEST(XsensConfigurator, StaleAndUnrelatedRepliesAreIgnored) {
  XsensConfigurator c = legacy_configurator();
  c.start(0);
  EXPECT_EQ(sent_mid(c.poll(0)), mid::kGoToConfig);
  c.on_reply(reply(0x31), 1);
  EXPECT_EQ(sent_mid(c.poll(1)), mid::kReqDid);
  c.on_reply(reply(0x31), 2);  // a late Ack to a resent GoToConfig
  c.on_reply(reply(0xD1), 2);  // not what is awaited
  EXPECT_EQ(c.ignored_replies(), 2U);
  EXPECT_EQ(c.current_step(), ConfigStep::req_did);
  EXPECT_FALSE(c.failed());
}

TEST(XsensConfigurator, ShortDeviceIdFails) {
  XsensConfigurator c = legacy_configurator();
  c.start(0);
  ack_until(c, mid::kReqDid, 0);
  c.on_reply(reply(0x01, {0x01, 0x02}), 1);
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.error(), "xsens: DeviceID reply to ReqDID carries 2 bytes, expected at least 4");
}

TEST(XsensConfigurator, WakeUpIsAcknowledgedAndRestartsTheSequence) {
  XsensConfigurator c = legacy_configurator();
  c.start(0);
  ack_until(c, mid::kSetPeriod, 0);
  c.on_reply(reply(0x3E), 10);  // the device rebooted mid-sequence
  EXPECT_EQ(sent(c.poll(10)), (Bytes{0xFA, 0xFF, 0x3F, 0x00, 0xC2}));
  EXPECT_EQ(sent_mid(c.poll(10)), mid::kGoToConfig);
  EXPECT_EQ(c.wakeups(), 1U);
  c.on_reply(reply(0x31), 11);
  run_to_done(c, 11);
}

TEST(XsensConfigurator, WakeUpAfterDoneReconfigures) {
  XsensConfigurator c = legacy_configurator();
  c.start(0);
  run_to_done(c, 0);
  ASSERT_TRUE(c.done());
  c.on_reply(reply(0x3E), 5);
  EXPECT_EQ(sent_mid(c.poll(5)), mid::kWakeUpAck);
  EXPECT_EQ(sent_mid(c.poll(5)), mid::kGoToConfig);
  EXPECT_EQ(c.state(), XsensConfigurator::State::running);
}

TEST(XsensConfigurator, TooManyWakeUpsFail) {
  XsensParams p = default_params();  // max_wakeups 3
  XsensConfigurator c(make_device_setup(p), make_timing(p));
  c.start(0);
  for (int i = 0; i < 3; ++i) {
    c.on_reply(reply(0x3E), i);
    EXPECT_EQ(sent_mid(c.poll(i)), mid::kWakeUpAck);
    EXPECT_EQ(sent_mid(c.poll(i)), mid::kGoToConfig);
  }
  EXPECT_FALSE(c.failed());
  c.on_reply(reply(0x3E), 4);
  ASSERT_TRUE(c.failed());
  EXPECT_EQ(c.error(), "xsens: device sent WakeUp 4 times during configuration (is it rebooting?)");
  EXPECT_EQ(sent_mid(c.poll(4)), mid::kWakeUpAck) << "still answered, so it stays in config";
}

TEST(XsensParams, DefaultsAreTheOriginalCarsSetup) {
  const XsensParams p = default_params();
  EXPECT_EQ(p.mode, "legacy");
  EXPECT_EQ(p.reply_timeout_s, 0.5);
  EXPECT_EQ(p.attempts, 2);
  const XsensDeviceSetup s = make_device_setup(p);
  EXPECT_EQ(s.legacy.output_mode, 0x0006);
  EXPECT_EQ(s.legacy.output_settings, 0x80000049U);
  EXPECT_EQ(s.legacy_period_ticks, 1152);
  EXPECT_EQ(make_timing(p).reply_timeout_ns, 500 * kMs);
  EXPECT_EQ(make_parser_config(p).legacy.output_settings, 0x80000049U);
}

TEST(XsensParams, LoadsFromTomlAndRejectsBadCombinations) {
  XsensParams p{};
  config::Loader loader;
  loader.bind(xsens_params(), p);
  loader.load_string(
      "[drivers.xsens]\nmode = \"mtdata2\"\nrate_hz = 400\n"
      "legacy_output_settings = 0x80000045\n",
      "test.toml");
  EXPECT_EQ(p.mode, "mtdata2");
  EXPECT_EQ(p.legacy_output_settings, 0x80000045);
  EXPECT_EQ(make_device_setup(p).outputs[2].rate_hz, 400);
  EXPECT_THROW(loader.load_string("[drivers.xsens]\nrate_hz = 513\n", "t.toml"),
               config::ConfigError);
  p.rate_hz = 30;  // does not divide 400
  EXPECT_THROW((void)make_device_setup(p), std::invalid_argument);
  p.mode = "legacy";
  EXPECT_EQ(make_device_setup(p).legacy_period_ticks, 3840);  // 115200 / 30
}

}  // namespace
}  // namespace fsae::drivers::xsens
