#include "car/app/safety_watch.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <condition_variable>

namespace fsae::car {
namespace {

// The inode of the segment the name holds now; 0 when there is none.
ino_t inode_of(const std::string& name) {
  const int fd = ::shm_open(name.c_str(), O_RDONLY, 0);
  if (fd < 0) return 0;
  struct stat st {};
  const bool ok = ::fstat(fd, &st) == 0;
  ::close(fd);
  return ok ? st.st_ino : 0;
}

}  // namespace

SafetyWatch::SafetyWatch(std::string shm_name, std::chrono::milliseconds poll_period, Log log)
    : name_(std::move(shm_name)), poll_(poll_period), log_(std::move(log)) {
  mappings_.reserve(16);
}

SafetyWatch::~SafetyWatch() {
  stop();
}

bool SafetyWatch::try_attach(std::string& error) {
  const ino_t inode = inode_of(name_);
  if (inode == 0 || inode == inode_) return false;
  try {
    mappings_.push_back(ipc::ShmObject<msg::SafetyShm>::attach(name_));
  } catch (const ipc::ShmError& e) {
    error = e.what();
    return false;
  }
  inode_ = inode;
  current_.store(mappings_.back().get(), std::memory_order_release);
  attachments_.fetch_add(1);
  return true;
}

std::string SafetyWatch::attach_first_blocking(std::chrono::milliseconds wait) {
  const auto deadline = std::chrono::steady_clock::now() + wait;
  std::string error;
  do {
    if (try_attach(error)) return "";
    if (!error.empty()) return error;  // there, but not ours: waiting will not change it
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  } while (std::chrono::steady_clock::now() < deadline);
  return "safety_link.shm_name " + name_ + ": no watchdog segment within " +
         std::to_string(wait.count()) + " ms (is fsae-watchdog running?)";
}

void SafetyWatch::start() {
  thread_ = std::thread([this] { watch(); });
}

void SafetyWatch::stop() {
  {
    const std::lock_guard lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void SafetyWatch::watch() {
  std::string last_error;
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, poll_, [this] { return stop_.load(); })) {
    std::string error;
    if (try_attach(error)) {
      log_("watchdog segment " + name_ + " replaced (a restarted watchdog, pid " +
           std::to_string(mappings_.back().segment().header().creator_pid) +
           "): attached to the new one; the car stays braked until it is armed again");
      last_error.clear();
    } else if (!error.empty() && error != last_error) {
      log_("watchdog segment " + name_ + " replaced by one we cannot use: " + error);
      last_error = error;
    }
  }
}

}  // namespace fsae::car
