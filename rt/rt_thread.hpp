#pragma once
// A thread created with an explicit stack size (std::thread cannot set one, and with
// mlockall(MCL_FUTURE) the default 8 MiB stack would all be locked), that applies the RT
// thread set-up to itself before running its body.

#include <pthread.h>

#include <cstddef>
#include <functional>
#include <string>

#include "rt/thread_setup.hpp"

namespace fsae::rt {

class RtThread {
 public:
  using Body = std::function<void(const RtSetupReport&)>;

  // Starts the thread: it sets its name (15 characters at most are kept), runs
  // setup_current_thread(config) and passes the report to body. Throws std::invalid_argument
  // when the stack cannot hold the configured prefault plus 64 KiB of headroom, and
  // std::system_error when the thread cannot be created.
  RtThread(std::string name, const RtThreadConfig& config, std::size_t stack_bytes, Body body);
  RtThread(const RtThread&) = delete;
  RtThread& operator=(const RtThread&) = delete;
  ~RtThread();  // joins

  void join();

 private:
  static void* trampoline(void* self);

  std::string name_;
  RtThreadConfig config_;
  Body body_;
  pthread_t thread_{};
  bool joinable_ = false;
};

}  // namespace fsae::rt
