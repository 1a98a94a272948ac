#pragma once
// The service manager's end of sd_notify for tests: a datagram socket the test owns, bound
// where NOTIFY_SOCKET will point, with SO_PASSCRED so every message carries its sender's pid
// (as systemd checks NotifyAccess=main).
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

namespace fsae::deploy::test {

struct Notification {
  pid_t pid = 0;
  std::string text;
};

class NotifyReceiver {
 public:
  explicit NotifyReceiver(std::string path) : path_(std::move(path)) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) throw std::runtime_error("notify receiver: socket failed");
    const int on = 1;
    ::setsockopt(fd_, SOL_SOCKET, SO_PASSCRED, &on, sizeof on);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    if (path_.size() + 1 > sizeof a.sun_path) throw std::runtime_error("notify path too long");
    std::memcpy(a.sun_path, path_.c_str(), path_.size() + 1);
    ::unlink(path_.c_str());
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      throw std::runtime_error("notify receiver: bind " + path_ + " failed");
    }
  }
  ~NotifyReceiver() {
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  NotifyReceiver(const NotifyReceiver&) = delete;
  NotifyReceiver& operator=(const NotifyReceiver&) = delete;

  [[nodiscard]] const std::string& path() const { return path_; }

  // Waits up to timeout_ms for one datagram (blocking).
  std::optional<Notification> receive_blocking(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    char buf[4096];
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(ucred))];
    iovec iov{buf, sizeof buf};
    msghdr m{};
    m.msg_iov = &iov;
    m.msg_iovlen = 1;
    m.msg_control = control;
    m.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(fd_, &m, 0);
    if (n < 0) return std::nullopt;
    Notification out;
    out.text.assign(buf, static_cast<std::size_t>(n));
    for (cmsghdr* c = CMSG_FIRSTHDR(&m); c != nullptr; c = CMSG_NXTHDR(&m, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_CREDENTIALS) {
        ucred cred{};
        std::memcpy(&cred, CMSG_DATA(c), sizeof cred);
        out.pid = cred.pid;
      }
    }
    return out;
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace fsae::deploy::test
