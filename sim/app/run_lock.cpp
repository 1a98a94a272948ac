#include "sim/app/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace fsae::sim::app {
namespace {

std::string errno_text() {
  return std::strerror(errno);
}

void write_pid(int fd) {
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
    throw std::runtime_error("cannot write our pid: " + errno_text());
  }
}

std::string read_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string s(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.empty() ? "unknown" : s;
}

}  // namespace

RunDirLock::RunDirLock(const std::filesystem::path& run_dir) {
  const std::string path = (run_dir / "fsae-sim.pid").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + errno_text());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = read_pid(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw std::runtime_error("cannot lock " + path + ": " + std::strerror(err));
    throw std::runtime_error("run directory " + run_dir.string() + " is in use by fsae-sim pid " +
                             holder + " (" + path +
                             " is locked); stop it or choose another --run-dir");
  }
  write_pid(fd_);
}

RunDirLock::~RunDirLock() {
  if (fd_ < 0) return;
  (void)::ftruncate(fd_, 0);  // no pid left behind once we are gone
  ::close(fd_);
}

namespace {

// True when fd is still the object the name points at (the last holder unlinks it on exit:
// a lock taken on an unlinked object would protect nothing). By path, not by opening it again:
// closing any descriptor of the object would drop our POSIX lock. Linux keeps POSIX shared
// memory in /dev/shm.
bool still_named(int fd, const std::string& name) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(("/dev/shm" + name).c_str(), &b) == 0 &&
         a.st_ino == b.st_ino && a.st_dev == b.st_dev;
}

}  // namespace

GpioBankClaim::GpioBankClaim(const std::string& shm_name) : owner_name_(shm_name + ".owner") {
  for (int attempt = 0;; ++attempt) {
    fd_ = ::shm_open(owner_name_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd_ < 0) throw std::runtime_error("cannot open " + owner_name_ + ": " + errno_text());
    struct flock lock {};
    lock.l_type = F_WRLCK;
    lock.l_whence = SEEK_SET;
    if (::fcntl(fd_, F_SETLK, &lock) != 0) break;
    if (still_named(fd_, owner_name_)) {
      write_pid(fd_);
      return;
    }
    ::close(fd_);  // the holder unlinked it as we locked it: take the new one
    fd_ = -1;
    if (attempt == 3) throw std::runtime_error("cannot claim " + owner_name_ + ": keeps changing");
  }
  const int err = errno;
  struct flock probe {};
  probe.l_type = F_WRLCK;
  probe.l_whence = SEEK_SET;
  const bool known = ::fcntl(fd_, F_GETLK, &probe) == 0 && probe.l_type != F_UNLCK;
  ::close(fd_);
  fd_ = -1;
  if (err != EACCES && err != EAGAIN) {
    throw std::runtime_error("cannot lock " + owner_name_ + ": " + std::strerror(err));
  }
  throw std::runtime_error("GPIO bank " + shm_name + " is in use by fsae-sim pid " +
                           (known ? std::to_string(probe.l_pid) : std::string("unknown")) +
                           " (drivers.gpio.shm_name); stop it or choose another name");
}

GpioBankClaim::~GpioBankClaim() {
  if (fd_ < 0) return;
  // Unlinked while still locked, so a newcomer either sees our lock or a fresh object.
  (void)::shm_unlink(owner_name_.c_str());
  ::close(fd_);
}

}  // namespace fsae::sim::app
