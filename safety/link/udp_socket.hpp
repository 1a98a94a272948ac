#pragma once
// A non-blocking UDP socket for the heartbeat link. open_*() and the constructor are start-up
// calls (may allocate, throw UdpError naming the address); try_receive() and send_to() are one
// non-blocking syscall each, allocation-free, safe in the watchdog's loop.

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace fsae::safety {

class UdpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct UdpPeer {
  sockaddr_in addr{};
  bool valid = false;
};

// Resolves a dotted IPv4 address ("127.0.0.1", "0.0.0.0") and port; throws UdpError.
[[nodiscard]] sockaddr_in make_address(const std::string& host, int port);

class UdpSocket {
 public:
  // Binds to host:port (port 0 = any free port). Throws UdpError.
  UdpSocket(const std::string& host, int port);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // One datagram into buf: true with `length` its real length (larger than buf.size() when it
  // was cut short, so oversized datagrams are recognised; 0 for an empty one). False when
  // nothing is waiting or on an error (counted in errors()).
  [[nodiscard]] bool try_receive(std::span<std::uint8_t> buf, UdpPeer& from,
                                 std::size_t& length) noexcept;
  [[nodiscard]] std::uint64_t errors() const noexcept { return errors_; }
  // False when the kernel refused (e.g. its buffer is full): the datagram is lost, as on a wire.
  [[nodiscard]] bool send_to(const UdpPeer& to, std::span<const std::uint8_t> bytes) noexcept;

  [[nodiscard]] int port() const noexcept { return port_; }
  [[nodiscard]] int fd() const noexcept { return fd_; }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::uint64_t errors_ = 0;
};

}  // namespace fsae::safety
