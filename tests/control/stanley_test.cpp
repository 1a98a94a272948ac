#include "control/controllers/stanley.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace fsae::control::controllers {
namespace {

constexpr StanleyConfig kC{1.0, 1.0, 0.42, 0.0};

TEST(ControlStanley, OnThePathAndAlignedSteersStraight) {
  StanleyState s;
  EXPECT_EQ(stanley_step(kC, s, 0.3, 0.3, 0.0, 5.0, 0.01), 0.0);
}

TEST(ControlStanley, LeftOfThePathSteersRightAndTheTermsAddUp) {
  StanleyState s;
  const double out = stanley_step(kC, s, 0.0, 0.0, 1.0, 4.0, 0.01);
  EXPECT_GT(out, 0.0);
  EXPECT_NEAR(s.cross_track_term_rad, std::atan2(1.0, 1.0 + 4.0), 1e-12);
  EXPECT_NEAR(out, std::atan2(1.0, 5.0) / 0.42, 1e-12);
  StanleyState r;
  EXPECT_LT(stanley_step(kC, r, 0.0, 0.0, -1.0, 4.0, 0.01), 0.0);
  // Heading error: path to the right of the car's heading (across north) gives a right steer.
  StanleyState h;
  (void)stanley_step(kC, h, 0.05, 2 * M_PI - 0.05, 0.0, 4.0, 0.01);
  EXPECT_NEAR(h.heading_term_rad, 0.1, 1e-9);
}

TEST(ControlStanley, SaturatesAndRateLimits) {
  StanleyState s;
  EXPECT_EQ(stanley_step(kC, s, 1.5, 0.0, 10.0, 0.0, 0.01), 1.0);
  const StanleyConfig limited{1.0, 1.0, 0.42, 2.0};
  StanleyState l;
  EXPECT_NEAR(stanley_step(limited, l, 1.5, 0.0, 10.0, 0.0, 0.01), 0.02, 1e-12);
  EXPECT_NEAR(stanley_step(limited, l, 1.5, 0.0, NAN, 0.0, 0.01), 0.02, 1e-12) << "NaN holds";
}

}  // namespace
}  // namespace fsae::control::controllers
