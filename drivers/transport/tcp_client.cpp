#include "drivers/transport/tcp_client.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>

namespace fsae::drivers {
namespace {

// Non-blocking connect with a deadline: connect() returns EINPROGRESS, poll for writability,
// then SO_ERROR tells how it ended.
int connect_one(const addrinfo* ai, int timeout_ms, int& err) {
  const int fd =
      ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
  if (fd < 0) {
    err = errno;
    return -1;
  }
  if (::connect(fd, ai->ai_addr, ai->ai_addrlen) != 0) {
    if (errno != EINPROGRESS) {
      err = errno;
      ::close(fd);
      return -1;
    }
    pollfd p{fd, POLLOUT, 0};
    const int n = ::poll(&p, 1, timeout_ms);
    int so_error = 0;
    socklen_t len = sizeof(so_error);
    if (n <= 0) {
      err = n == 0 ? ETIMEDOUT : errno;
      ::close(fd);
      return -1;
    }
    if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &so_error, &len) != 0 || so_error != 0) {
      err = so_error != 0 ? so_error : errno;
      ::close(fd);
      return -1;
    }
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof(one));
  return fd;
}

}  // namespace

int connect_tcp(const TcpSettings& settings, std::string& error) {
  const std::string where = "tcp " + settings.host + ":" + std::to_string(settings.port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(settings.port);
  if (const int rc = ::getaddrinfo(settings.host.c_str(), port.c_str(), &hints, &found); rc != 0) {
    error = where + ": " + ::gai_strerror(rc);
    return -1;
  }
  const std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> list(found, &::freeaddrinfo);
  int err = 0;
  for (const addrinfo* ai = found; ai != nullptr; ai = ai->ai_next) {
    const int fd = connect_one(ai, settings.connect_timeout_ms, err);
    if (fd >= 0) return fd;
  }
  error = where + ": connect: " + std::strerror(err);
  return -1;
}

}  // namespace fsae::drivers
