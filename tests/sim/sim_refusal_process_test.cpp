// Two real fsae-sim's on one run directory or one GPIO bank (issue 13 item 10): the second is
// refused with the first's pid named, and the first is left untouched (its truth.csv keeps
// growing, its devices.json stays, its bank stays attached and served).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "drivers/gpio/gpio_sim.hpp"
#include "sim/app/ctl_socket.hpp"
#include "tests/safety/processes.hpp"
#include "tests/safety/sim_lines.hpp"

namespace fsae::sim {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using safety::test::Child;
using safety::test::spawn;
using safety::test::wait_until;

struct TwoSims {
  fs::path root = fs::temp_directory_path() / ("fsae-sim-twice-" + std::to_string(::getpid()));
  fs::path dir_a = root / "a", dir_b = root / "b";
  std::string gpio_a = safety::test::unique_name("twice_a"),
              gpio_b = safety::test::unique_name("twice_b");
  std::string log_first = (root / "first.log").string();
  Child first;

  TwoSims() {
    fs::remove_all(root);
    fs::create_directories(root);
    first = start(dir_a, gpio_a, log_first);
    (void)wait_until([&] { return fs::exists(dir_a / "devices.json"); }, 10s);
  }
  ~TwoSims() {
    first.kill_and_reap();
    drivers::gpio::SimHardware::remove(gpio_a);
    drivers::gpio::SimHardware::remove(gpio_b);
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  static Child start(const fs::path& dir, const std::string& gpio, const std::string& log) {
    return spawn({FSAE_SIM_BINARY, "--scenario", "config/scenarios/paper-loop.toml", "--run-dir",
                  dir.string(), "--lidar-port", "0", "--duration", "60", "--rt-priority", "0",
                  "--set", "drivers.gpio.shm_name=" + gpio},
                 log);
  }
  static std::string text(const std::string& path) {
    std::ifstream f(path);
    return {std::istreambuf_iterator<char>(f), {}};
  }
  [[nodiscard]] std::uintmax_t truth_bytes() const { return fs::file_size(dir_a / "truth.csv"); }
  // The second fsae-sim's exit code and output.
  std::pair<int, std::string> second(const fs::path& dir, const std::string& gpio) const {
    const std::string log = (root / ("second-" + gpio.substr(1) + ".log")).string();
    Child c = start(dir, gpio, log);
    const int code = c.wait_exit();
    return {code, text(log)};
  }
};

TEST(SimRefusal, SecondSimOnTheSameRunDirectoryIsRefusedWithThePid) {
  TwoSims t;
  ASSERT_TRUE(fs::exists(t.dir_a / "devices.json")) << TwoSims::text(t.log_first);
  const std::uintmax_t before = t.truth_bytes();
  const auto [code, out] = t.second(t.dir_a, t.gpio_b);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("is in use by fsae-sim pid " + std::to_string(t.first.pid)), std::string::npos)
      << out;
  // The first is untouched: its files are there and its truth keeps growing from where it was.
  EXPECT_TRUE(fs::exists(t.dir_a / "devices.json"));
  EXPECT_TRUE(wait_until([&] { return t.truth_bytes() > before; }, 3s));
  EXPECT_EQ(TwoSims::text((t.dir_a / "fsae-sim.pid").string()), std::to_string(t.first.pid) + "\n");
  EXPECT_EQ(app::ctl_request_blocking((t.dir_a / "ctl.sock").string(), {"status"}).rfind("{", 0),
            0U);
  // Refused before it made a bank of its own.
  EXPECT_ANY_THROW((void)drivers::gpio::SimHardware::attach(t.gpio_b));
}

TEST(SimRefusal, SecondSimOnTheSameGpioBankIsRefusedWithThePid) {
  TwoSims t;
  ASSERT_TRUE(fs::exists(t.dir_a / "devices.json")) << TwoSims::text(t.log_first);
  const auto [code, out] = t.second(t.dir_b, t.gpio_a);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("GPIO bank " + t.gpio_a + " is in use by fsae-sim pid " +
                     std::to_string(t.first.pid)),
            std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(t.dir_b / "devices.json"));
  // The first's bank is still linked and still its: the dash e-stop it drives reads released.
  drivers::gpio::SimHardware bank = drivers::gpio::SimHardware::attach(t.gpio_a);
  EXPECT_GE(bank.line_count(), 14U);
  const std::uintmax_t before = t.truth_bytes();
  EXPECT_TRUE(wait_until([&] { return t.truth_bytes() > before; }, 3s));
  // Its loop (which may start after the refusal) drives the dash e-stop: active low, released.
  EXPECT_TRUE(wait_until([&] { return bank.level(safety::test::Lines::estop); }, 3s));
}

TEST(SimRefusal, ARunDirectoryAndBankFreedByAnExitAreTakenAgain) {
  TwoSims t;
  ASSERT_TRUE(fs::exists(t.dir_a / "devices.json"));
  t.first.signal(SIGTERM);
  EXPECT_EQ(t.first.wait_exit(), 0);
  Child again = TwoSims::start(t.dir_a, t.gpio_a, (t.root / "again.log").string());
  EXPECT_TRUE(wait_until([&] { return fs::exists(t.dir_a / "devices.json"); }, 10s))
      << TwoSims::text((t.root / "again.log").string());
  again.kill_and_reap();
}

}  // namespace
}  // namespace fsae::sim
