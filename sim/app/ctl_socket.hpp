#pragma once
// fsae-sim's control socket: a Unix stream socket in the run directory. A client connects,
// sends one command line, reads the one-line reply, and the server closes. Non-blocking on
// the server side, polled from the simulator's loop.

#include <functional>
#include <string>
#include <vector>

namespace fsae::sim::app {

class CtlServer {
 public:
  explicit CtlServer(std::string path);  // throws std::runtime_error
  ~CtlServer();
  CtlServer(const CtlServer&) = delete;
  CtlServer& operator=(const CtlServer&) = delete;

  // Serves every complete request waiting: handler(words) returns the reply line.
  void poll(const std::function<std::string(const std::vector<std::string>&)>& handler);
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  struct Client {
    int fd;
    std::string buf;
  };
  std::string path_;
  int listen_ = -1;
  std::vector<Client> clients_;
};

// Client side: sends the words as one line, returns the reply (throws std::runtime_error).
std::string ctl_request_blocking(const std::string& socket_path,
                                 const std::vector<std::string>& words);

}  // namespace fsae::sim::app
