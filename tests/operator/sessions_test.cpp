// Sessions and the login limit, on scripted time: expiry just before and just after the
// lifetime, the limit's boundary (max_failures - 1, max_failures) and its window, Retry-After
// rounded up; cookies picked out of a Cookie header.
#include "operator/sessions.hpp"

#include <gtest/gtest.h>

#include "operator/operator_params.hpp"

namespace fsae::op {
namespace {

constexpr std::int64_t kSec = 1'000'000'000;

TEST(Sessions, LiveUntilTheirLifetimeThenGone) {
  SessionTable t(10 * kSec);
  t.create("tok", "csrf", 100 * kSec);
  ASSERT_NE(t.find("tok", 110 * kSec - 1), nullptr);
  EXPECT_EQ(t.find("tok", 110 * kSec - 1)->csrf_token, "csrf");
  EXPECT_EQ(t.find("tok", 110 * kSec), nullptr);
  EXPECT_EQ(t.size(), 0U) << "an expired session is removed when looked up";
  EXPECT_EQ(t.find("", 0), nullptr);
  t.create("a", "x", 0);
  t.create("b", "y", 20 * kSec);  // a has expired by then: dropped on create
  EXPECT_EQ(t.size(), 1U);
  t.erase("b");
  EXPECT_EQ(t.find("b", 21 * kSec), nullptr);
}

TEST(LoginLimiter, RefusesAtTheLimitUntilTheOldestFailureLeavesTheWindow) {
  LoginLimiter l(3, 60 * kSec);
  EXPECT_EQ(l.retry_after_s("1.2.3.4", 0), 0);
  l.record_failure("1.2.3.4", 0);
  l.record_failure("1.2.3.4", 10 * kSec);
  EXPECT_EQ(l.retry_after_s("1.2.3.4", 11 * kSec), 0) << "two failures of three: still allowed";
  l.record_failure("1.2.3.4", 20 * kSec);
  EXPECT_EQ(l.retry_after_s("1.2.3.4", 20 * kSec), 40) << "until the first leaves at 60 s";
  EXPECT_EQ(l.retry_after_s("1.2.3.4", 59 * kSec + 1), 1) << "rounded up, never 0 while refused";
  EXPECT_EQ(l.retry_after_s("1.2.3.4", 60 * kSec), 0);
  EXPECT_EQ(l.retry_after_s("5.6.7.8", 20 * kSec), 0) << "per address";
}

TEST(Cookies, TheNamedValueOnly) {
  EXPECT_EQ(cookie_value("fsae_session=abc", "fsae_session"), "abc");
  EXPECT_EQ(cookie_value("x=1; fsae_session=abc; y=2", "fsae_session"), "abc");
  EXPECT_EQ(cookie_value("not_fsae_session=abc", "fsae_session"), "");
  EXPECT_EQ(cookie_value("fsae_session_old=abc", "fsae_session"), "");
  EXPECT_EQ(cookie_value("", "fsae_session"), "");
}

TEST(Tokens, AreLongAndDifferent) {
  const std::string a = random_token(), b = random_token();
  EXPECT_EQ(a.size(), 64U);
  EXPECT_NE(a, b);
}

TEST(Listen, HostAndPortOrAnErrorNamingTheKey) {
  const ListenAddress a = parse_listen("127.0.0.1:8080");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 8080);
  EXPECT_EQ(parse_listen("0.0.0.0:0").port, 0);
  EXPECT_EQ(parse_listen("h:65535").port, 65535);
  for (const char* bad : {"127.0.0.1", ":80", "h:", "h:65536", "h:8o", "h:-1", "h:123456"}) {
    try {
      (void)parse_listen(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("operator.listen"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fsae::op
