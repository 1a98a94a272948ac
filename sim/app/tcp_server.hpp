#pragma once
// The IBEO's TCP server: one client at a time (the Lux accepts one host), non-blocking.
// Output is queued up to a cap while the socket is full; beyond it whole writes are dropped
// and counted, so a slow client can never stall the simulator.

#include <cstdint>
#include <span>
#include <string>

namespace fsae::sim::app {

class TcpServer {
 public:
  // Start-up: binds address:port (port 0 picks a free one), throws std::runtime_error.
  TcpServer(const std::string& address, int port);
  ~TcpServer();
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  [[nodiscard]] int port() const { return port_; }
  // Accepts a waiting client (replacing the current one); true when a new client arrived.
  bool poll_accept();
  [[nodiscard]] bool connected() const { return client_ >= 0; }
  std::size_t read_some(std::span<std::uint8_t> buf);
  void send(const std::string& bytes);
  [[nodiscard]] std::uint64_t dropped_bytes() const { return dropped_; }

 private:
  void flush();
  void drop_client();
  int listen_ = -1;
  int client_ = -1;
  int port_ = 0;
  std::string pending_;
  std::uint64_t dropped_ = 0;
};

}  // namespace fsae::sim::app
