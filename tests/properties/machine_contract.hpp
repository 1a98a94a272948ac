#pragma once
// The default-deny contract (style.md §10, issue 16), one typed suite with every state machine
// that grants permission to drive an instance. An adapter brings its machine to permission
// with every input fresh, names its inputs, spoils and restores each, names the machine's
// re-arm inputs (held levels that must not count as an edge) and its own way back, says
// whether a trip is latched now, and lists its timeouts with the limits written again in the
// adapter, independently of the code:
//   - any stale or invalid input revokes permission at the next step, and it stays revoked;
//   - a latching trip holds with the input restored and the re-arm inputs held; only the
//     machine's sequence of fresh edges brings permission back;
//   - every timeout (and every wait before permission) is swept at limit - 2 .. limit + 2
//     ticks, each point asserted, for a tick
//     of 1 ns (the time argument's resolution) and of the machine's period (opendbc's
//     boundary tests).
// A binary instantiates it with INSTANTIATE_TYPED_TEST_SUITE_P(Name, DefaultDeny, Types).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace fsae::props {

struct MachineInput {
  const char* name;
  bool latches;  // false: the machine follows the input and another one latches (its note says)
};

struct MachineTimeout {
  const char* name;
  std::int64_t limit_ns;
  bool trips_at_limit;  // true: an age equal to the limit already revokes
  // A wait before permission (a delay, not a staleness): granted once age >= limit.
  bool grants_after = false;
};

template <class A>
class DefaultDeny : public testing::Test {};
TYPED_TEST_SUITE_P(DefaultDeny);

TYPED_TEST_P(DefaultDeny, PermissionIsNotThereBeforeItIsEarned) {
  using A = TypeParam;
  auto m = A::make_idle();
  for (int i = 0; i < 10; ++i) {
    A::tick(*m);
    EXPECT_FALSE(A::permitted(*m)) << "tick " << i << " with healthy inputs but no arming";
  }
  auto p = A::make_permitted();
  EXPECT_TRUE(A::permitted(*p)) << "the adapter's arming sequence did not give permission";
}

TYPED_TEST_P(DefaultDeny, AnyStaleInputRevokesPermission) {
  using A = TypeParam;
  const auto inputs = A::inputs();
  ASSERT_FALSE(inputs.empty());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    auto m = A::make_permitted();
    ASSERT_TRUE(A::permitted(*m)) << inputs[i].name;
    A::make_stale(*m, i);
    A::tick(*m);
    EXPECT_FALSE(A::permitted(*m)) << inputs[i].name << ": permission kept at the next step";
    for (int k = 0; k < 5; ++k) {
      A::tick(*m);
      EXPECT_FALSE(A::permitted(*m)) << inputs[i].name << ": permission back " << k + 2
                                     << " steps later with the input still stale";
    }
  }
}

TYPED_TEST_P(DefaultDeny, ALatchNeedsAFreshEdge) {
  using A = TypeParam;
  const auto inputs = A::inputs();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    auto m = A::make_permitted();
    A::hold_rearm_inputs(*m, true);
    A::tick(*m);
    ASSERT_TRUE(A::permitted(*m)) << inputs[i].name
                                  << ": holding the re-arm inputs while permitted";
    A::make_stale(*m, i);
    A::tick(*m);
    ASSERT_FALSE(A::permitted(*m)) << inputs[i].name;
    EXPECT_EQ(A::latched(*m), inputs[i].latches) << inputs[i].name;
    A::make_fresh(*m, i);
    if (!inputs[i].latches) {
      A::tick(*m);
      EXPECT_TRUE(A::permitted(*m)) << inputs[i].name << " is declared non-latching";
      continue;
    }
    // One second and more of fresh input with the re-arm inputs held high: no edge, no way
    // back, and the trip stays latched (not merely unpermitted).
    for (int k = 0; k < 300; ++k) {
      A::tick(*m);
      ASSERT_FALSE(A::permitted(*m))
          << inputs[i].name << ": re-armed by a held level after " << k + 1 << " steps";
      ASSERT_TRUE(A::latched(*m)) << inputs[i].name << ": the trip unlatched by a held level after "
                                  << k + 1 << " steps";
    }
    A::hold_rearm_inputs(*m, false);
    A::tick(*m);
    EXPECT_FALSE(A::permitted(*m)) << inputs[i].name << ": re-armed by a falling edge alone";
    // The machine's own sequence of fresh edges brings it back: the latch is not a dead end.
    EXPECT_EQ(A::recover(*m), "") << inputs[i].name;
    EXPECT_TRUE(A::permitted(*m)) << inputs[i].name;
  }
}

TYPED_TEST_P(DefaultDeny, EveryTimeoutIsSweptAroundItsLimit) {
  using A = TypeParam;
  const auto timeouts = A::timeouts();
  ASSERT_FALSE(timeouts.empty());
  for (std::size_t t = 0; t < timeouts.size(); ++t) {
    const MachineTimeout& to = timeouts[t];
    for (const std::int64_t tick_ns : {std::int64_t{1}, A::kPeriodNs}) {
      for (std::int64_t d = -2; d <= 2; ++d) {
        const std::int64_t age_ns = to.limit_ns + d * tick_ns;
        const bool want = to.grants_after     ? age_ns >= to.limit_ns
                          : to.trips_at_limit ? age_ns < to.limit_ns
                                              : age_ns <= to.limit_ns;
        auto m = A::make_permitted();
        ASSERT_TRUE(A::permitted(*m));
        EXPECT_EQ(A::permitted_at_age(*m, t, age_ns), want)
            << to.name << ": age " << age_ns << " ns = limit " << (d < 0 ? "" : "+") << d << " x "
            << tick_ns << " ns (limit " << to.limit_ns << " ns, "
            << (to.grants_after     ? "granted from"
                : to.trips_at_limit ? "revoked at"
                                    : "kept at")
            << " the limit)";
      }
    }
  }
}

REGISTER_TYPED_TEST_SUITE_P(DefaultDeny, PermissionIsNotThereBeforeItIsEarned,
                            AnyStaleInputRevokesPermission, ALatchNeedsAFreshEdge,
                            EveryTimeoutIsSweptAroundItsLimit);

struct MachineNames {
  template <class A>
  // NOLINTNEXTLINE(readability-identifier-naming): GoogleTest's NameGenerator API
  static std::string GetName(int) {
    return A::kName;
  }
};

}  // namespace fsae::props
