// car/client against a real control segment created here, with this test's thread answering
// on the ring as control's loop does: the reply with the command's seq is the answer and
// replies left by senders that gave up are skipped; no reply is a timeout; seqs increase
// across clients through the lock file; a map goes into the slot after the loaded generation;
// a segment of another layout is refused naming both versions.
#include "car/client/control_client.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <thread>

#include "car/client/command_lock.hpp"

namespace fsae::car::client {
namespace {

class Client : public ::testing::Test {
 protected:
  void SetUp() override {
    name_ = "/fsae_client_test_" + std::to_string(::getpid());
    lock_ = (std::filesystem::temp_directory_path() /
             ("fsae-client-test-" + std::to_string(::getpid()) + ".lock"))
                .string();
    ipc::ShmSegment::remove(name_);
    shm_.emplace(ipc::ShmObject<msg::ControlShm>::create(name_));
  }
  void TearDown() override {
    ipc::ShmSegment::remove(name_);
    std::filesystem::remove(lock_);
  }
  // Answers the next command as control would, after a stale reply for another seq.
  std::thread answer_once(msg::Refusal refusal) {
    return std::thread([this, refusal] {
      msg::ControlShm& s = **shm_;
      msg::OperatorCommand c{};
      while (!s.commands.try_pop(c)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      msg::OperatorReply stale{};
      stale.seq = c.seq + 1000;
      (void)s.replies.try_push(stale);
      msg::OperatorReply r{};
      r.version = msg::OperatorReply::kVersion;
      r.seq = c.seq;
      r.refusal = static_cast<std::uint8_t>(refusal);
      std::snprintf(r.text, sizeof r.text, "kind %u slot %u gen %u", c.kind, c.map_slot,
                    c.map_generation);
      (void)s.replies.try_push(r);
    });
  }
  std::string name_, lock_;
  std::optional<ipc::ShmObject<msg::ControlShm>> shm_;
};

TEST_F(Client, TheReplyWithTheCommandsSeqIsItsAnswer) {
  ControlClient client(name_, lock_);
  std::thread control = answer_once(msg::Refusal::not_in_this_mode);
  msg::OperatorCommand c{};
  c.kind = static_cast<std::uint8_t>(msg::OperatorCommandKind::set_mode);
  const CommandOutcome r = client.send_blocking(c, 10.0);
  control.join();
  ASSERT_EQ(r.kind, CommandOutcome::Kind::answered);
  EXPECT_FALSE(r.accepted());
  EXPECT_EQ(r.refusal(), msg::Refusal::not_in_this_mode);
  EXPECT_EQ(r.text(), "kind 1 slot 0 gen 0");
}

TEST_F(Client, NoReplyIsATimeoutAndSeqsIncreaseAcrossClients) {
  ControlClient a(name_, lock_), b(name_, lock_);
  const CommandOutcome first = a.send_blocking({}, 0.05);
  EXPECT_EQ(first.kind, CommandOutcome::Kind::timed_out);
  msg::OperatorCommand left{};
  ASSERT_TRUE((*shm_)->commands.try_pop(left));
  const CommandOutcome second = b.send_blocking({}, 0.05);
  EXPECT_EQ(second.seq, first.seq + 1) << "one lock file, one sequence";
}

TEST_F(Client, AMapGoesIntoTheSlotAfterTheLoadedGeneration) {
  msg::VehicleState s{};
  s.map_generation = 4;  // slot 0 is the car's; 5 goes into slot 1
  (*shm_)->state.store(s);
  ControlClient client(name_, lock_);
  auto m = std::make_unique<msg::Map>();
  m->waypoint_count = 7;
  std::thread control = answer_once(msg::Refusal::accepted);
  const CommandOutcome r = client.load_map_blocking(*m, 10.0);
  control.join();
  ASSERT_TRUE(r.accepted());
  EXPECT_EQ(r.text(), "kind 2 slot 1 gen 5");
  EXPECT_EQ((*shm_)->map_slots[1].waypoint_count, 7U);
}

struct OtherLayout {
  static constexpr std::uint32_t kLayoutVersion = msg::ControlShm::kLayoutVersion + 1;
  std::uint64_t x;
};

TEST(ClientLayout, ASegmentOfAnotherLayoutIsRefusedNamingBothVersions) {
  const std::string name = "/fsae_client_layout_" + std::to_string(::getpid());
  ipc::ShmSegment::remove(name);
  auto other = ipc::ShmObject<OtherLayout>::create(name);
  try {
    ControlClient client(name);
    ADD_FAILURE() << "attached to another layout";
  } catch (const ipc::ShmError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::to_string(msg::ControlShm::kLayoutVersion)), std::string::npos)
        << what;
    EXPECT_NE(what.find(std::to_string(OtherLayout::kLayoutVersion)), std::string::npos) << what;
  }
  ipc::ShmSegment::remove(name);
}

}  // namespace
}  // namespace fsae::car::client
