#include "basestation/host_port.hpp"

#include <stdexcept>

namespace fsae::basestation {

HostPort parse_host_port(const std::string& key, const std::string& text, int min_port,
                         const std::string& example) {
  const std::size_t colon = text.rfind(':');
  const auto bad = [&] {
    return std::runtime_error(key + ": '" + text + "' is not HOST:PORT with PORT in [" +
                              std::to_string(min_port) + ", 65535] (e.g. " + example + ")");
  };
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) throw bad();
  HostPort a;
  a.host = text.substr(0, colon);
  const std::string port = text.substr(colon + 1);
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) throw bad();
  a.port = std::stoi(port);
  if (a.port < min_port || a.port > 65535) throw bad();
  return a;
}

}  // namespace fsae::basestation
