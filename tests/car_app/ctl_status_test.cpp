// `fsae-control ctl status` against a control segment this test owns: each way a car can be
// absent (never stored, stopped storing, killed mid-store) is said as "no car", by name.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "car/app/ctl_tool.hpp"
#include "ipc/shm_segment.hpp"
#include "msg/control_segment.hpp"
#include "rt/clock.hpp"
#include "tests/ipc/test_support.hpp"

namespace fsae::car {
namespace {

struct Said {
  int code;
  std::string out, err;
};

class CtlStatus : public ::testing::Test {
 protected:
  Said status() {
    CtlOptions o;
    o.control_shm_name = guard_.name();
    o.lock_file = ::testing::TempDir() + "ctl-status-" + std::to_string(::getpid()) + ".lock";
    const std::vector<std::string> words{"status"};
    std::ostringstream out, err;
    const int code = run_ctl_blocking(o, words, out, err);
    return {code, out.str(), err.str()};
  }
  void store_state_aged(std::int64_t age_ns) {
    msg::VehicleState s{};
    s.stamp_ns = rt::monotonic_now_ns() - age_ns;
    shm_->state.store(s);
  }

  ipc::test_support::ShmNameGuard guard_{"ctl_status"};
  ipc::ShmObject<msg::ControlShm> shm_ = ipc::ShmObject<msg::ControlShm>::create(guard_.name());
};

TEST_F(CtlStatus, AFreshStateIsPrintedAndAccepted) {
  store_state_aged(0);
  const Said r = status();
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"car_mode\""), std::string::npos) << r.out;
}

TEST_F(CtlStatus, ASegmentNeverStoredHoldsNoStateYet) {
  const Said r = status();
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("holds no state yet"), std::string::npos) << r.err;
}

TEST_F(CtlStatus, AStateOverASecondOldIsNoCar) {
  store_state_aged(2 * rt::kNsPerSec);
  const Said r = status();
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no car: its state is 2"), std::string::npos) << r.err;
}

TEST_F(CtlStatus, AWriterKilledMidStoreIsNoCarNotNoStateYet) {
  // The CI failure this fixes: fsae-control SIGKILLed between the two sequence stores.
  store_state_aged(0);
  ipc::test::SeqlockAccess::set_sequence(shm_->state, shm_->state.sequence() + 1);
  const Said r = status();
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no car: its state is unreadable"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace fsae::car
