#pragma once
// TCP client connections (the IBEO Lux is a TCP server on port 12002), with a connect timeout,
// TCP_NODELAY (commands are small) and keep-alive so a silently dead peer is noticed.

#include <cstdint>
#include <string>

namespace fsae::drivers {

struct TcpSettings {
  std::string host;  // numeric IPv4/IPv6 address or a name
  std::uint16_t port = 0;
  int connect_timeout_ms = 1000;
};

// Connects; returns a non-blocking fd, or -1 with `error` naming host:port and the reason.
int connect_tcp(const TcpSettings& settings, std::string& error);

}  // namespace fsae::drivers
