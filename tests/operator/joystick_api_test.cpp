// fsae-operator's joystick receiver (operator.joystick_listen) over real UDP, with a real
// fsae-control and fsae-sim but no watchdog (operator_rig's car, as car_api_test.cpp): every
// kind of bad datagram refused and counted by its name, replays and a second session refused,
// control's refusal outside manual mode counted by its reason, fresh ones forwarded in manual
// mode; and a real fsae-basestation whose joystick (a FIFO) goes away and comes back: it says
// so on its status line, stops sending while it is gone and resumes in the same session.
// No watchdog here, so nothing moves: driving is joystick_test.cpp, on the whole car.
#include <gtest/gtest.h>

#include "basestation/drive_datagram.hpp"
#include "safety/link/key_file.hpp"
#include "tests/operator/joystick_rig.hpp"

namespace fsae::op::test {
namespace {

using namespace std::chrono_literals;
namespace bs = basestation;

class JoystickApi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(safety::crypto_init());
    key_file_ = keygen(rig_.dir() / "joystick.key");
    key_ = safety::load_key_file(key_file_);
    port_ = safety::test::free_udp_port();
    ASSERT_NO_THROW(rig_.start_car());
    ASSERT_NO_THROW(rig_.start_operator(
        {"operator.joystick_listen=127.0.0.1:" + std::to_string(port_),
         "operator.joystick_key_file=" + key_file_,
         // Longer than any pause of this test under a sanitizer: a second session is refused
         // (the switch time itself is swept in tests/basestation).
         "operator.joystick_session_switch_s=30"}));
    console_ = Console(rig_.port());
    ASSERT_EQ(console_.login(kPassword).status, 200);
    to_.addr = safety::make_address("127.0.0.1", port_);
    to_.valid = true;
  }
  void send(std::span<const std::uint8_t> bytes) { ASSERT_TRUE(socket_.send_to(to_, bytes)); }
  [[nodiscard]] nlohmann::json joystick() const { return console_.get("/api/joystick").json(); }
  // Waits until `count` datagrams have been received in all.
  bool received(std::uint64_t count) const {
    return eventually([&] { return joystick()["received"].get<std::uint64_t>() >= count; }, 10s);
  }

  Rig rig_;
  Console console_{0};
  std::string key_file_;
  safety::LinkKey key_;
  int port_ = 0;
  safety::UdpSocket socket_{"127.0.0.1", 0};
  safety::UdpPeer to_;
};

TEST_F(JoystickApi, BadDatagramsAreRefusedByNameAndFreshOnesForwardedOnlyInManualMode) {
  bs::DriveSender sender(key_, 0xABCD);
  bs::DriveBytes b{};
  sender.make(1, 0.5F, 0.25F, 0.0F, true, b);
  send(std::span(b.data(), 20));  // truncated
  std::vector<std::uint8_t> longer(b.begin(), b.end());
  longer.push_back(0);
  send(longer);
  safety::LinkKey other = key_;
  other.bytes[0] ^= 1;
  bs::DriveSender forger(other, 0xBEEF);
  bs::DriveBytes forged{};
  forger.make(1, 0.5F, 1.0F, 0.0F, true, forged);
  send(forged);
  bs::DriveBytes wild{};
  sender.make(2, 1.5F, 0.0F, 0.0F, true, wild);  // steering 1.5
  send(wild);
  ASSERT_TRUE(received(4)) << joystick().dump();
  nlohmann::json j = joystick();
  EXPECT_EQ(j["refused"]["truncated"], 1) << j.dump();
  EXPECT_EQ(j["refused"]["oversized"], 1) << j.dump();
  EXPECT_EQ(j["refused"]["bad_mac"], 1) << j.dump();
  EXPECT_EQ(j["refused"]["out_of_range"], 1) << j.dump();
  EXPECT_EQ(j["fresh"], 0);
  EXPECT_TRUE(j["last"].is_null());
  EXPECT_TRUE(j["last_age_s"].is_null());

  // Idle: fresh, forwarded, and refused by control with its reason.
  send(b);
  ASSERT_TRUE(eventually(
      [&] { return joystick()["control_refused"].value("not_in_this_mode", 0) == 1; }, 10s))
      << joystick().dump();
  send(b);  // the same bytes again: a replay
  ASSERT_TRUE(received(6));
  j = joystick();
  EXPECT_EQ(j["refused"]["old_sequence"], 1) << j.dump();
  EXPECT_EQ(j["forwarded"], 0);
  EXPECT_EQ(j["last"]["steering"], 0.5);
  EXPECT_EQ(j["last"]["sequence"], 1);

  // Manual mode: forwarded and accepted. Another session while this one talks: refused.
  ASSERT_EQ(console_.post("/api/control/mode", {{"mode", "manual"}}).status, 200);
  sender.make(3, -0.5F, 0.0F, 0.5F, false, b);
  send(b);
  ASSERT_TRUE(eventually([&] { return joystick()["forwarded"] == 1; }, 10s)) << joystick().dump();
  bs::DriveSender second(key_, 0x5EC0);
  second.make(4, 0.0F, 1.0F, 0.0F, true, b);
  send(b);
  ASSERT_TRUE(received(8));
  j = joystick();
  EXPECT_EQ(j["refused"]["wrong_session"], 1) << j.dump();
  EXPECT_EQ(j["forwarded"], 1) << j.dump();
  EXPECT_EQ(j["fresh"], 2) << "sequences 1 and 3: " << j.dump();
  EXPECT_EQ(j["last"]["deadman_held"], false);
  EXPECT_EQ(j["failed"], 0) << j.dump();
  EXPECT_GE(j["last_age_s"].get<double>(), 0.0);
}

TEST_F(JoystickApi, ALostJoystickIsReportedStopsTheDatagramsAndIsReopenedWhenItComesBack) {
  safety::UdpSocket heartbeat_sink("127.0.0.1", 0);
  Stick stick(rig_.dir() / "stick");
  Station station;
  station.child =
      safety::test::spawn(station_command(rig_.dir() / "stick", heartbeat_sink.port(), port_,
                                          keygen(rig_.dir() / "heartbeat.key"), key_file_),
                          (rig_.dir() / "station.log").string());
  const auto fresh = [&] { return joystick()["fresh"].get<std::uint64_t>(); };
  const auto log_has = [&](const std::string& s) {
    return rig_.log("station.log").find(s) != std::string::npos;
  };
  ASSERT_TRUE(eventually([&] { return fresh() >= 5; }, 10s)) << joystick().dump() << "\n"
                                                             << rig_.log("station.log");
  EXPECT_TRUE(log_has("joystick ok")) << rig_.log("station.log");

  stick.unplug();
  ASSERT_TRUE(eventually([&] { return log_has("joystick lost"); }, 10s)) << rig_.log("station.log");
  // Give datagrams already on their way time to land; then none come.
  std::this_thread::sleep_for(300ms);
  const std::uint64_t while_lost = fresh();
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(fresh(), while_lost) << "no datagrams without a joystick";

  stick.replug();
  EXPECT_TRUE(eventually([&] { return fresh() >= while_lost + 5; }, 10s))
      << joystick().dump() << "\n"
      << rig_.log("station.log");
  const std::string text = rig_.log("station.log");
  EXPECT_NE(text.find("joystick ok", text.find("joystick lost")), std::string::npos)
      << "the status line says it is back: " << text;
  const nlohmann::json j = joystick();
  EXPECT_EQ(j["refused"]["wrong_session"], 0) << "the same boot's session: " << j.dump();
  EXPECT_EQ(j["refused"]["old_sequence"], 0) << j.dump();
  EXPECT_EQ(j["refused"]["bad_mac"], 0) << j.dump();
}

}  // namespace
}  // namespace fsae::op::test
