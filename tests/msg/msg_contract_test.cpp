// The contracts of msg/: every record fits shared memory, every enum value has a name, and a
// segment created by one side is seen by another attachment with the same layout (and a
// different layout version is refused, naming both).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <string>

#include "ipc/shm_segment.hpp"
#include "msg/actuator_command.hpp"
#include "msg/control_segment.hpp"
#include "msg/safety_segment.hpp"

namespace fsae::msg {
namespace {

static_assert(ipc::ShmPayload<ControlShm>);
static_assert(ipc::ShmPayload<SafetyShm>);

TEST(msg_Contract, EveryCarModeAndRefusalHasAName) {
  for (std::uint8_t m = 0; m < kCarModeCount; ++m) {
    EXPECT_STRNE(to_string(static_cast<CarMode>(m)), "?") << int(m);
  }
  EXPECT_STREQ(to_string(static_cast<CarMode>(kCarModeCount)), "?");
  for (std::uint8_t r = 0; r <= static_cast<std::uint8_t>(Refusal::nothing_recorded); ++r) {
    EXPECT_STRNE(to_string(static_cast<Refusal>(r)), "?") << int(r);
  }
}

TEST(msg_Contract, LayoutVersionsChangeWithEveryRecord) {
  // The segment's version is built from its records' versions: each record's digit place.
  EXPECT_EQ(ControlShm::kLayoutVersion % 100, Map::kVersion);
  EXPECT_EQ(ControlShm::kLayoutVersion / 100 % 100, OperatorReply::kVersion);
  EXPECT_EQ(ControlShm::kLayoutVersion / 10'000 % 100, OperatorCommand::kVersion);
  EXPECT_EQ(ControlShm::kLayoutVersion / 1'000'000 % 100, VehicleState::kVersion);
  EXPECT_EQ(ControlShm::kLayoutVersion / 100'000'000, ScanSnapshot::kVersion);
  EXPECT_EQ(SafetyShm::kLayoutVersion,
            1000 * ControlHeartbeat::kVersion + WatchdogStatus::kVersion);
}

struct OtherLayout {
  static constexpr std::uint32_t kLayoutVersion = ControlShm::kLayoutVersion + 1;
  ControlShm shm;
};

TEST(msg_Contract, ControlSegmentRoundTripAndVersionRefusal) {
  const std::string name = "/fsae_msg_test_" + std::to_string(::getpid());
  auto owner = ipc::ShmObject<ControlShm>::create(name, ipc::IfExists::replace);
  auto peer = ipc::ShmObject<ControlShm>::attach(name, std::chrono::milliseconds(100));
  OperatorCommand c{};
  c.version = OperatorCommand::kVersion;
  c.seq = 7;
  c.kind = static_cast<std::uint8_t>(OperatorCommandKind::set_mode);
  c.mode = static_cast<std::uint8_t>(CarMode::record);
  ASSERT_TRUE(peer->commands.try_push(c));
  OperatorCommand got{};
  ASSERT_TRUE(owner->commands.try_pop(got));
  EXPECT_EQ(got.seq, 7u);
  EXPECT_EQ(got.mode, static_cast<std::uint8_t>(CarMode::record));
  VehicleState v{};
  v.version = VehicleState::kVersion;
  v.cycle = 42;
  owner->state.store(v);
  VehicleState seen{};
  ASSERT_TRUE(peer->state.try_load(seen));
  EXPECT_EQ(seen.cycle, 42u);
  try {
    (void)ipc::ShmObject<OtherLayout>::attach(name, std::chrono::milliseconds(50));
    FAIL() << "a segment of another layout version was attached";
  } catch (const ipc::ShmError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::to_string(ControlShm::kLayoutVersion)), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(OtherLayout::kLayoutVersion)), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace fsae::msg
