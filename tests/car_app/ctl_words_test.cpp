// `fsae-control ctl` words: each verb to its command, every malformed word refused by name,
// ranges checked at and just past their limits (written here, not taken from the code).
#include "car/app/ctl_words.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace fsae::car {
namespace {

CtlParse parse(std::vector<std::string> w) {
  return parse_ctl_words(w);
}

msg::OperatorCommandKind kind(const CtlParse& p) {
  return static_cast<msg::OperatorCommandKind>(p.request.command.kind);
}

TEST(CtlWords, EveryModeByName) {
  for (const auto& [word, mode] : std::vector<std::pair<std::string, msg::CarMode>>{
           {"idle", msg::CarMode::idle},
           {"record", msg::CarMode::record},
           {"manual", msg::CarMode::manual},
           {"stopped", msg::CarMode::stopped},
           {"autonomous", msg::CarMode::autonomous}}) {
    const CtlParse p = parse({"mode", word});
    ASSERT_TRUE(p.ok) << word << ": " << p.error;
    EXPECT_EQ(kind(p), msg::OperatorCommandKind::set_mode);
    EXPECT_EQ(p.request.command.mode, static_cast<std::uint8_t>(mode));
    EXPECT_EQ(p.request.command.version, msg::OperatorCommand::kVersion);
    EXPECT_EQ(p.request.command.laps, 0);
  }
}

TEST(CtlWords, AutonomousLapsAtTheirBoundaries) {
  EXPECT_EQ(parse({"mode", "autonomous", "--laps", "1"}).request.command.laps, 1);
  EXPECT_EQ(parse({"mode", "autonomous", "--laps", "65535"}).request.command.laps, 65535);
  for (const std::string bad : {"0", "65536", "2.5", "x", "-1"}) {
    const CtlParse p = parse({"mode", "autonomous", "--laps", bad});
    EXPECT_FALSE(p.ok) << bad;
    EXPECT_EQ(p.error,
              "mode autonomous: --laps must be a whole number in [1, 65535], got '" + bad + "'");
  }
  EXPECT_FALSE(parse({"mode", "idle", "--laps", "2"}).ok) << "laps only for autonomous";
  EXPECT_EQ(parse({"mode", "idle", "now"}).error, "mode idle: takes no argument");
}

TEST(CtlWords, AMalformedWordIsRefusedByName) {
  EXPECT_EQ(parse({"mode", "fast"}).error,
            "mode: expected idle|record|autonomous|manual|stopped, got 'fast'");
  EXPECT_EQ(parse({"mode"}).error, "mode: which mode? (idle|record|autonomous|manual|stopped)");
  const CtlParse unknown = parse({"fly"});
  EXPECT_FALSE(unknown.ok);
  EXPECT_EQ(unknown.error.rfind("unknown word 'fly'; words: ", 0), 0U) << unknown.error;
  EXPECT_FALSE(parse({}).ok);
  EXPECT_EQ(parse({"status", "x"}).error, "status: takes no argument");
  EXPECT_EQ(parse({"load-map"}).error, "load-map: expected one FILE");
}

TEST(CtlWords, DriveAxesAtAndJustPastTheirLimits) {
  const CtlParse p = parse({"drive", "-1", "1", "0"});
  ASSERT_TRUE(p.ok) << p.error;
  EXPECT_EQ(kind(p), msg::OperatorCommandKind::manual_drive);
  EXPECT_FLOAT_EQ(p.request.command.steering, -1.0F);
  EXPECT_FLOAT_EQ(p.request.command.throttle, 1.0F);
  EXPECT_TRUE(parse({"drive", "1", "0", "1"}).ok);
  EXPECT_EQ(parse({"drive", "1.001", "0", "0"}).error,
            "drive: STEER must be a number in [-1, 1], got '1.001'");
  EXPECT_EQ(parse({"drive", "0", "-0.001", "0"}).error,
            "drive: THROTTLE must be a number in [0, 1], got '-0.001'");
  EXPECT_EQ(parse({"drive", "0", "0", "1.5"}).error,
            "drive: BRAKE must be a number in [0, 1], got '1.5'");
  EXPECT_EQ(parse({"drive", "0", "0.5x", "0"}).error,
            "drive: THROTTLE must be a number in [0, 1], got '0.5x'");
  EXPECT_EQ(parse({"drive", "nan", "0", "0"}).error,
            "drive: STEER must be a number in [-1, 1], got 'nan'");
  EXPECT_EQ(parse({"drive", "0", "0.2", "0.2"}).error,
            "drive: THROTTLE and BRAKE cannot both be > 0");
  EXPECT_EQ(parse({"drive", "0", "0"}).error, "drive: expected STEER THROTTLE BRAKE");
}

TEST(CtlWords, MapStatusAndSave) {
  const CtlParse map = parse({"load-map", "maps/lap.wyp"});
  ASSERT_TRUE(map.ok);
  EXPECT_EQ(map.request.action, CtlAction::load_map);
  EXPECT_EQ(map.request.map_file, "maps/lap.wyp");
  EXPECT_EQ(kind(map), msg::OperatorCommandKind::load_map);
  EXPECT_EQ(parse({"status"}).request.action, CtlAction::status);
  const CtlParse save = parse({"save-recording"});
  EXPECT_EQ(kind(save), msg::OperatorCommandKind::save_recording);
  EXPECT_EQ(save.request.action, CtlAction::command);
}

}  // namespace
}  // namespace fsae::car
