#include "sim/app/ctl_socket.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace fsae::sim::app {
namespace {

constexpr std::size_t kMaxRequest = 512;

sockaddr_un address(const std::string& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  if (path.size() >= sizeof a.sun_path) {
    throw std::runtime_error("ctl socket path too long (" + std::to_string(path.size()) +
                             " bytes): " + path);
  }
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  return a;
}

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

CtlServer::CtlServer(std::string path) : path_(std::move(path)) {
  const sockaddr_un a = address(path_);
  ::unlink(path_.c_str());
  listen_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_ < 0 || ::bind(listen_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0 ||
      ::listen(listen_, 4) != 0) {
    throw std::runtime_error("ctl socket " + path_ + ": " + std::strerror(errno));
  }
}

CtlServer::~CtlServer() {
  for (auto& c : clients_) ::close(c.fd);
  if (listen_ >= 0) ::close(listen_);
  ::unlink(path_.c_str());
}

void CtlServer::poll(const std::function<std::string(const std::vector<std::string>&)>& handler) {
  for (int fd; (fd = ::accept4(listen_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC)) >= 0;) {
    clients_.push_back({fd, {}});
  }
  for (std::size_t i = 0; i < clients_.size();) {
    Client& c = clients_[i];
    char buf[256];
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n > 0) c.buf.append(buf, static_cast<std::size_t>(n));
    const auto nl = c.buf.find('\n');
    const bool closed = n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK);
    if (nl != std::string::npos || c.buf.size() > kMaxRequest || closed) {
      std::string reply;
      if (nl == std::string::npos && !closed) {
        reply = "error: request longer than 512 bytes";
      } else if (nl != std::string::npos || !c.buf.empty()) {
        reply = handler(split_words(c.buf.substr(0, nl)));
      }
      reply += '\n';
      (void)::send(c.fd, reply.data(), reply.size(), MSG_NOSIGNAL);
      ::close(c.fd);
      clients_.erase(clients_.begin() + static_cast<std::ptrdiff_t>(i));
      continue;
    }
    ++i;
  }
}

std::string ctl_request_blocking(const std::string& socket_path,
                                 const std::vector<std::string>& words) {
  const sockaddr_un a = address(socket_path);
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string err = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot reach fsae-sim at " + socket_path + ": " + err);
  }
  std::string line;
  for (const auto& w : words) line += (line.empty() ? "" : " ") + w;
  line += '\n';
  (void)::send(fd, line.data(), line.size(), MSG_NOSIGNAL);
  std::string reply;
  pollfd p{fd, POLLIN, 0};
  char buf[1024];
  while (::poll(&p, 1, 5000) > 0) {
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) break;
    reply.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (reply.empty()) throw std::runtime_error("fsae-sim closed the ctl socket without a reply");
  if (reply.back() == '\n') reply.pop_back();
  return reply;
}

}  // namespace fsae::sim::app
