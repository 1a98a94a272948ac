// The simulated backend in one process: both sides on one bank.
#include "drivers/gpio/gpio_sim.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivers/gpio/gpio_params.hpp"
#include "rt/alloc_guard.hpp"
#include "shm_name.hpp"

namespace fsae::drivers::gpio {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kNames = {"trip_relay", "brake_interlock", "dash_estop"};

LineRequest output(std::string name, bool active_low = false, bool initial = false) {
  LineRequest r;
  r.line_name = std::move(name);
  r.direction = Direction::output;
  r.active_low = active_low;
  r.initial_active = initial;
  r.consumer = "gpio-test";
  return r;
}

TEST(GpioSim, OutputByNameAndInputByOffset) {
  test::ShmName shm;
  SimHardware hw = SimHardware::create(shm.name, kNames);
  SimChip chip(shm.name);
  EXPECT_EQ(chip.name(), "sim:" + shm.name);
  const LineHandle relay = chip.request(output("trip_relay", false, true));
  EXPECT_TRUE(hw.level(0));  // initial value applied at the request
  LineRequest in;
  in.offset = 2;
  const LineHandle estop = chip.request(in);
  EXPECT_TRUE(chip.set(relay, false));
  EXPECT_FALSE(hw.level(0));
  EXPECT_FALSE(chip.set(estop, true));  // an input cannot be driven from our side
  EXPECT_TRUE(hw.drive(2, true));
  EXPECT_EQ(chip.get(estop), true);
  EXPECT_FALSE(hw.drive(0, true));  // the hardware side cannot drive our output
  const SimLineState s = hw.state(0);
  EXPECT_TRUE(s.requested);
  EXPECT_EQ(s.direction, Direction::output);
  EXPECT_EQ(s.changes, 2U);  // low -> high at the request, high -> low at set(false)
  EXPECT_EQ(hw.find("dash_estop"), 2U);
  EXPECT_FALSE(hw.find("nope").has_value());
}

TEST(GpioSim, ActiveLowInvertsBothWays) {
  test::ShmName shm;
  SimHardware hw = SimHardware::create(shm.name, kNames);
  SimChip chip(shm.name);
  const LineHandle il = chip.request(output("brake_interlock", true));
  EXPECT_TRUE(hw.level(1));  // inactive = high on an active-low line
  EXPECT_TRUE(chip.set(il, true));
  EXPECT_FALSE(hw.level(1));
  EXPECT_TRUE(hw.active(1));
  EXPECT_TRUE(hw.state(1).active_low);
  LineRequest in;
  in.line_name = "dash_estop";
  in.active_low = true;
  const LineHandle estop = chip.request(in);
  EXPECT_TRUE(hw.drive(2, false));  // pressed: pulled low
  EXPECT_EQ(chip.get(estop), true);
  EXPECT_TRUE(hw.drive(2, true));
  EXPECT_EQ(chip.get(estop), false);
}

TEST(GpioSim, UnknownLinesAndDoubleRequestsAreErrors) {
  test::ShmName shm;
  SimHardware hw = SimHardware::create(shm.name, kNames);
  SimChip chip(shm.name);
  try {
    (void)chip.request(output("horn"));
    FAIL();
  } catch (const GpioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no line 'horn'"));
    EXPECT_THAT(e.what(), HasSubstr(shm.name));
  }
  LineRequest bad;
  bad.offset = 3;
  EXPECT_THROW((void)chip.request(bad), GpioError);
  bad.offset = -1;
  EXPECT_THROW((void)chip.request(bad), GpioError);
  (void)chip.request(output("trip_relay"));
  try {
    (void)chip.request(output("trip_relay"));
    FAIL();
  } catch (const GpioError& e) {
    EXPECT_THAT(e.what(), HasSubstr("line 'trip_relay' already requested by pid"));
    EXPECT_THAT(e.what(), HasSubstr("'gpio-test'"));
  }
  SimChip other(shm.name);  // a second chip object in the same process
  EXPECT_THROW((void)other.request(output("trip_relay")), GpioError);
}

TEST(GpioSim, LinesAreReleasedWithTheChip) {
  test::ShmName shm;
  SimHardware hw = SimHardware::create(shm.name, kNames);
  {
    SimChip chip(shm.name);
    (void)chip.request(output("trip_relay"));
    EXPECT_TRUE(hw.state(0).requested);
  }
  EXPECT_FALSE(hw.state(0).requested);
  SimChip again(shm.name);
  EXPECT_NO_THROW((void)again.request(output("trip_relay")));
}

TEST(GpioSim, BadBanksAreRejected) {
  test::ShmName shm;
  EXPECT_THROW((void)SimHardware::create(shm.name, std::vector<std::string>{"a", "a"}), GpioError);
  EXPECT_THROW((void)SimHardware::create(shm.name, std::vector<std::string>{""}), GpioError);
  EXPECT_THROW((void)SimHardware::create(shm.name, std::vector<std::string>(65, "x")), GpioError);
  EXPECT_THROW((void)SimHardware::attach(shm.name), GpioError);
}

TEST(GpioSim, SetAndGetAllocateNothing) {
  ASSERT_TRUE(rt::alloc_counting_active());
  test::ShmName shm;
  SimHardware hw = SimHardware::create(shm.name, kNames);
  SimChip chip(shm.name);
  const LineHandle relay = chip.request(output("trip_relay"));
  LineRequest in;
  in.line_name = "dash_estop";
  const LineHandle estop = chip.request(in);
  const auto before = rt::thread_heap_calls();
  int seen = 0;
  for (int i = 0; i < 1000; ++i) {
    seen += chip.set(relay, (i & 1) != 0) ? 1 : 0;
    seen += chip.get(estop).value_or(false) ? 1 : 0;
  }
  EXPECT_EQ((rt::thread_heap_calls() - before).total(), 0U);
  EXPECT_EQ(seen, 1000);
  EXPECT_FALSE(chip.set(LineHandle{}, true));
  EXPECT_FALSE(chip.get(LineHandle{}).has_value());
}

TEST(GpioSim, BankFromTheDeclaredConfig) {
  test::ShmName shm;
  GpioParams p = gpio_section().defaults();
  p.shm_name = shm.name;
  SimHardware hw = create_sim_hardware(p);
  EXPECT_EQ(hw.line_count(), 14U);
  const auto chip = open_chip(p);
  const auto specs = parse_line_specs(p.lines);
  std::vector<LineHandle> handles;
  for (const LineSpec& spec : specs) handles.push_back(chip->request(to_request(spec, "test")));
  // Every output starts inactive: the trip relay open, the brake release low (brake applied).
  EXPECT_FALSE(hw.level(*hw.find("trip_relay")));
  EXPECT_FALSE(hw.level(*hw.find("brake_release")));
  EXPECT_TRUE(hw.drive(*hw.find("arm_button"), false));  // pressed (active low)
  EXPECT_EQ(chip->get(handles[9]), true);
}

}  // namespace
}  // namespace fsae::drivers::gpio
