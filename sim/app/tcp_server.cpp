#include "sim/app/tcp_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fsae::sim::app {
namespace {
// Two seconds of 12.5 Hz scans (~18 KB each) and their object lists.
constexpr std::size_t kPendingCap = 512 * 1024;
}  // namespace

TcpServer::TcpServer(const std::string& address, int port) {
  listen_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_ < 0) throw std::runtime_error(std::string("lidar: socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    ::close(listen_);
    throw std::runtime_error("lidar: bad listen address '" + address + "'");
  }
  if (::bind(listen_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listen_, 1) != 0) {
    const std::string err = std::strerror(errno);
    ::close(listen_);
    throw std::runtime_error("lidar: cannot listen on " + address + ":" + std::to_string(port) +
                             ": " + err);
  }
  socklen_t len = sizeof a;
  ::getsockname(listen_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

TcpServer::~TcpServer() {
  drop_client();
  if (listen_ >= 0) ::close(listen_);
}

void TcpServer::drop_client() {
  if (client_ >= 0) ::close(client_);
  client_ = -1;
  pending_.clear();
}

bool TcpServer::poll_accept() {
  const int fd = ::accept4(listen_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd < 0) return false;
  drop_client();
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  client_ = fd;
  return true;
}

std::size_t TcpServer::read_some(std::span<std::uint8_t> buf) {
  if (client_ < 0) return 0;
  const ssize_t n = ::recv(client_, buf.data(), buf.size(), 0);
  if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
    drop_client();  // the host closed or reset the connection
    return 0;
  }
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void TcpServer::flush() {
  while (client_ >= 0 && !pending_.empty()) {
    const ssize_t n = ::send(client_, pending_.data(), pending_.size(), MSG_NOSIGNAL);
    if (n > 0) {
      pending_.erase(0, static_cast<std::size_t>(n));
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      return;
    } else {
      drop_client();
    }
  }
}

void TcpServer::send(const std::string& bytes) {
  if (client_ < 0) {
    dropped_ += bytes.size();
    return;
  }
  if (pending_.size() + bytes.size() > kPendingCap) {
    dropped_ += bytes.size();
  } else {
    pending_ += bytes;
  }
  flush();
}

}  // namespace fsae::sim::app
