// The console's security rules against a real fsae-operator (issue 14 §3, operator/API.md):
// every /api/ path answers 401 without a session; a bad password 401, then 429 with
// Retry-After even for the right one; a forged Origin or a missing/wrong CSRF token 403 and
// nothing done; a body over operator.max_body_bytes 413; malformed JSON 400 naming the field
// and the store unchanged; the cookie HttpOnly and SameSite=Strict. No car is needed for
// these: with none, a command that passed the checks answers 503, one that did not 401/403.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <fstream>

#include "tests/operator/operator_rig.hpp"

namespace fsae::op::test {
namespace {

class Security : public ::testing::Test {
 protected:
  void SetUp() override { rig_.start_operator({"operator.login_max_failures=3"}); }
  Rig rig_;
};

TEST_F(Security, EveryApiPathAnswers401WithoutASession) {
  Console anonymous(rig_.port());
  for (const char* path : {"/api/state", "/api/events", "/api/maps", "/api/maps/loop", "/api/runs",
                           "/api/session", "/api/status", "/api/nothing-here"}) {
    const Http h = anonymous.get(path);
    EXPECT_EQ(h.status, 401) << path << ": " << h.body;
    EXPECT_NE(h.json()["error"].get<std::string>().find("session"), std::string::npos) << path;
  }
  const Http mode = anonymous.post("/api/control/mode", {{"mode", "idle"}});
  EXPECT_EQ(mode.status, 401) << mode.body;
}

TEST_F(Security, LoginSetsAStrictHttpOnlyCookieAndTheCsrfToken) {
  Console console(rig_.port());
  const Http h = console.login(kPassword);
  ASSERT_EQ(h.status, 200) << h.body;
  const std::string cookie = h.header("Set-Cookie");
  EXPECT_NE(cookie.find("fsae_session="), std::string::npos) << cookie;
  EXPECT_NE(cookie.find("HttpOnly"), std::string::npos) << cookie;
  EXPECT_NE(cookie.find("SameSite=Strict"), std::string::npos) << cookie;
  EXPECT_EQ(h.json()["csrf_token"].get<std::string>().size(), 64U);
  EXPECT_EQ(console.get("/api/maps").status, 200);
  EXPECT_EQ(console.get("/api/session").json()["csrf_token"], h.json()["csrf_token"]);
  EXPECT_EQ(console.send("POST", "/api/logout", "").status, 204);
  EXPECT_EQ(console.get("/api/maps").status, 401) << "the session ends at logout";
}

TEST_F(Security, BadLoginsAre401ThenEveryTry429WithRetryAfter) {
  Console console(rig_.port());
  // operator.login_max_failures = 3, written again here: three wrong tries are answered...
  for (int i = 0; i < 3; ++i) {
    const Http h = console.login("wrong password " + std::to_string(i));
    EXPECT_EQ(h.status, 401) << i << ": " << h.body;
  }
  // ...the fourth is refused before the password is looked at, the right one too.
  const Http limited = console.login(kPassword);
  EXPECT_EQ(limited.status, 429) << limited.body;
  const int retry_s = std::stoi(limited.header("Retry-After"));
  EXPECT_GT(retry_s, 0);
  EXPECT_LE(retry_s, 60) << "operator.login_window_s is 60 s by default";
  EXPECT_EQ(console.get("/api/maps").status, 401) << "no session came of it";
}

TEST_F(Security, AMalformedLoginIs400NamingTheField) {
  Console console(rig_.port());
  auto c = httplib::Client("127.0.0.1", rig_.port());
  const auto r = c.Post("/api/login", R"({"pass": "x"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(r->body.find("password"), std::string::npos) << r->body;
  const auto cross = c.Post("/api/login", {{"Origin", "http://evil.example"}},
                            nlohmann::json{{"password", kPassword}}.dump(), "application/json");
  ASSERT_TRUE(cross);
  EXPECT_EQ(cross->status, 403) << "a cross-site page must not log the browser in";
}

TEST_F(Security, AForgedOriginOrCsrfTokenIs403AndNothingIsSaved) {
  Console console(rig_.port());
  ASSERT_EQ(console.login(kPassword).status, 200);
  const std::string map = example_map_json().dump();
  const Http forged_origin =
      console.send("PUT", "/api/maps/loop", map, {{"Origin", "http://evil.example"}});
  EXPECT_EQ(forged_origin.status, 403) << forged_origin.body;
  EXPECT_NE(forged_origin.body.find("Origin"), std::string::npos);
  const Http no_origin = console.send("PUT", "/api/maps/loop", map, {}, true, false);
  EXPECT_EQ(no_origin.status, 403) << no_origin.body;
  const Http no_csrf = console.send("PUT", "/api/maps/loop", map, {}, false, true);
  EXPECT_EQ(no_csrf.status, 403) << no_csrf.body;
  EXPECT_NE(no_csrf.body.find("X-CSRF-Token"), std::string::npos);
  const Http wrong_csrf = console.send("PUT", "/api/maps/loop", map, {{"X-CSRF-Token", "00"}});
  EXPECT_EQ(wrong_csrf.status, 403) << wrong_csrf.body;
  EXPECT_EQ(console.get("/api/maps").json().size(), 0U) << "nothing was saved";
  // The same request with both is saved: the refusals were the checks, not the request.
  EXPECT_EQ(console.send("PUT", "/api/maps/loop", map).status, 200);
  EXPECT_EQ(console.get("/api/maps").json().size(), 1U);
}

TEST_F(Security, ABodyOverTheLimitIs413) {
  Console console(rig_.port());
  ASSERT_EQ(console.login(kPassword).status, 200);
  // operator.max_body_bytes = 2 MiB by default, written again here.
  constexpr std::size_t kLimit = 2u << 20;
  const Http over = console.send("PUT", "/api/maps/big", std::string(kLimit + 1, ' '));
  EXPECT_EQ(over.status, 413) << over.body;
  EXPECT_NE(over.body.find("max_body_bytes"), std::string::npos) << over.body;
  // Just under the limit is read (and refused as what it is: not JSON).
  const Http under = console.send("PUT", "/api/maps/big", std::string(kLimit - 1, ' '));
  EXPECT_EQ(under.status, 400) << under.body;
  EXPECT_FALSE(std::filesystem::exists(rig_.map_dir() / "big.wyp"));
}

TEST_F(Security, ThePasswordFileIsAnArgon2HashOnlyItsOwnerCanRead) {
  namespace fs = std::filesystem;
  const fs::path pw = rig_.dir() / "password";
  EXPECT_EQ(fs::status(pw).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
  std::ifstream in(pw);
  std::string hash;
  std::getline(in, hash);
  EXPECT_EQ(hash.rfind("$argon2id$", 0), 0U) << hash;
  EXPECT_EQ(hash.find(kPassword), std::string::npos);
  // Under 8 characters is refused and writes nothing.
  const fs::path other = rig_.dir() / "short";
  const std::string cmd = std::string("echo 1234567 | ") + FSAE_OPERATOR_BINARY + " passwd " +
                          other.string() + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_FALSE(fs::exists(other));
}

}  // namespace
}  // namespace fsae::op::test
