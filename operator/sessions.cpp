#include "operator/sessions.hpp"

#include <sodium.h>

#include <stdexcept>

namespace fsae::op {

std::string random_token() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
  unsigned char bytes[32];
  randombytes_buf(bytes, sizeof bytes);
  char hex[2 * sizeof bytes + 1];
  sodium_bin2hex(hex, sizeof hex, bytes, sizeof bytes);
  return hex;
}

void SessionTable::create(const std::string& token, const std::string& csrf_token,
                          std::int64_t now_ns) {
  // Expired sessions are dropped here too, so the table stays as small as the live ones.
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    it = it->second.expires_ns <= now_ns ? sessions_.erase(it) : std::next(it);
  }
  sessions_[token] = Session{csrf_token, now_ns + lifetime_ns_};
}

const Session* SessionTable::find(const std::string& token, std::int64_t now_ns) {
  const auto it = sessions_.find(token);
  if (it == sessions_.end()) return nullptr;
  if (it->second.expires_ns <= now_ns) {
    sessions_.erase(it);
    return nullptr;
  }
  return &it->second;
}

std::int64_t LoginLimiter::retry_after_s(const std::string& address, std::int64_t now_ns) {
  const auto it = failures_ns_.find(address);
  if (it == failures_ns_.end()) return 0;
  std::deque<std::int64_t>& f = it->second;
  while (!f.empty() && f.front() + window_ns_ <= now_ns) f.pop_front();
  if (f.empty()) {
    failures_ns_.erase(it);
    return 0;
  }
  if (f.size() < max_failures_) return 0;
  const std::int64_t wait_ns = f.front() + window_ns_ - now_ns;
  return (wait_ns + 999'999'999) / 1'000'000'000;
}

void LoginLimiter::record_failure(const std::string& address, std::int64_t now_ns) {
  failures_ns_[address].push_back(now_ns);
}

std::string cookie_value(const std::string& header, const std::string& name) {
  std::size_t pos = 0;
  while (pos < header.size()) {
    while (pos < header.size() && (header[pos] == ' ' || header[pos] == ';')) ++pos;
    const std::size_t end = std::min(header.find(';', pos), header.size());
    const std::string pair = header.substr(pos, end - pos);
    const std::size_t eq = pair.find('=');
    if (eq != std::string::npos && pair.compare(0, eq, name) == 0 && eq == name.size()) {
      return pair.substr(eq + 1);
    }
    pos = end + 1;
  }
  return "";
}

}  // namespace fsae::op
