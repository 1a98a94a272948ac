#include "safety/link/udp_socket.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace fsae::safety {

sockaddr_in make_address(const std::string& host, int port) {
  if (port < 0 || port > 65535) {
    throw UdpError("udp address '" + host + ":" + std::to_string(port) + "': port out of range");
  }
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    throw UdpError("udp address '" + host + "': not a dotted IPv4 address");
  }
  return a;
}

UdpSocket::UdpSocket(const std::string& host, int port) {
  const sockaddr_in a = make_address(host, port);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw UdpError(std::string("udp socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int err = errno;
    ::close(fd_);
    throw UdpError("udp bind " + host + ":" + std::to_string(port) + ": " + std::strerror(err));
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  port_ = ntohs(bound.sin_port);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::try_receive(std::span<std::uint8_t> buf, UdpPeer& from,
                            std::size_t& length) noexcept {
  socklen_t len = sizeof from.addr;
  const ssize_t n = ::recvfrom(fd_, buf.data(), buf.size(), MSG_DONTWAIT | MSG_TRUNC,
                               reinterpret_cast<sockaddr*>(&from.addr), &len);
  if (n < 0) {
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++errors_;
    return false;
  }
  from.valid = true;
  length = static_cast<std::size_t>(n);
  return true;
}

bool UdpSocket::send_to(const UdpPeer& to, std::span<const std::uint8_t> bytes) noexcept {
  if (!to.valid) return false;
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                             reinterpret_cast<const sockaddr*>(&to.addr), sizeof to.addr);
  return n == static_cast<ssize_t>(bytes.size());
}

}  // namespace fsae::safety
