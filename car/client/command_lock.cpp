#include "car/client/command_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "rt/clock.hpp"

namespace fsae::car::client {

std::string default_lock_file(const std::string& control_shm_name) {
  std::string base = control_shm_name;
  for (char& c : base) c = c == '/' ? '_' : c;
  return (std::filesystem::temp_directory_path() / ("fsae-ctl" + base + ".lock")).string();
}

CommandLock::CommandLock(const std::string& path, double wait_s) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open the ctl lock file");
  const std::int64_t deadline = rt::monotonic_now_ns() + std::llround(wait_s * 1e9);
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (rt::monotonic_now_ns() > deadline) {
      ::close(fd_);
      throw std::runtime_error(path + ": another sender holds the car's command ring");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

CommandLock::~CommandLock() {
  ::close(fd_);
}

std::uint32_t CommandLock::next_seq() {
  char buf[32] = {};
  const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
  const unsigned long last = n > 0 ? std::strtoul(buf, nullptr, 10) : 0;
  const auto next = static_cast<std::uint32_t>(last + 1);
  const std::string text = std::to_string(next) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) < 0) {
    throw std::runtime_error("cannot update the ctl lock file");
  }
  return next;
}

}  // namespace fsae::car::client
