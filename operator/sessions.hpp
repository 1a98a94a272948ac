#pragma once
// Console sessions and the login rate limit. Pure: time is an argument, tokens come from the
// caller (random_token() draws them), so tests script both. Not thread-safe: the server holds
// one mutex around them.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <string>

namespace fsae::op {

// 32 random bytes as hex (libsodium randombytes_buf): the session token and the CSRF token.
[[nodiscard]] std::string random_token();

struct Session {
  std::string csrf_token;
  std::int64_t expires_ns = 0;
};

class SessionTable {
 public:
  explicit SessionTable(std::int64_t lifetime_ns) : lifetime_ns_(lifetime_ns) {}
  void create(const std::string& token, const std::string& csrf_token, std::int64_t now_ns);
  // The live session of that token, or nullptr (unknown or expired; an expired one is removed).
  [[nodiscard]] const Session* find(const std::string& token, std::int64_t now_ns);
  void erase(const std::string& token) { sessions_.erase(token); }
  [[nodiscard]] std::size_t size() const { return sessions_.size(); }

 private:
  std::int64_t lifetime_ns_;
  std::map<std::string, Session> sessions_;
};

// At most max_failures failed logins per address within window_ns; then every try, right or
// wrong, is refused until the oldest failure leaves the window.
class LoginLimiter {
 public:
  LoginLimiter(int max_failures, std::int64_t window_ns)
      : max_failures_(static_cast<std::size_t>(max_failures)), window_ns_(window_ns) {}
  // 0 when `address` may try now, else the whole seconds until it may (Retry-After).
  [[nodiscard]] std::int64_t retry_after_s(const std::string& address, std::int64_t now_ns);
  void record_failure(const std::string& address, std::int64_t now_ns);

 private:
  std::size_t max_failures_;
  std::int64_t window_ns_;
  std::map<std::string, std::deque<std::int64_t>> failures_ns_;
};

// The value of cookie `name` in a Cookie header ("" when absent).
[[nodiscard]] std::string cookie_value(const std::string& cookie_header, const std::string& name);

}  // namespace fsae::op
