#pragma once
// "HOST:PORT" settings (basestation.operator_address, operator.listen, operator.joystick_listen).
// Start-up only; throws std::runtime_error naming the key.

#include <string>

namespace fsae::basestation {

struct HostPort {
  std::string host;
  int port = 0;
};

// "127.0.0.1:8080" -> {127.0.0.1, 8080}; PORT in [min_port, 65535]. The error names `key`,
// the text and `example`.
[[nodiscard]] HostPort parse_host_port(const std::string& key, const std::string& text,
                                       int min_port, const std::string& example);

}  // namespace fsae::basestation
