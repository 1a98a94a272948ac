#pragma once
// One fsae-sim per run directory and per GPIO bank (issue 13 item 10: a second fsae-sim on the
// same directory truncated the first's truth.csv, and on the same bank unlinked it). Both are
// claimed before anything is touched; a claim held by a live process is refused with its pid,
// and the kernel drops the claim when its holder dies, so a crashed run never blocks the next.

#include <filesystem>
#include <string>

namespace fsae::sim::app {

// DIR/fsae-sim.pid, flock'ed for the life of this object, holding our pid. Throws
// std::runtime_error naming the holder's pid when another process holds it.
class RunDirLock {
 public:
  explicit RunDirLock(const std::filesystem::path& run_dir);
  ~RunDirLock();
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;

 private:
  int fd_ = -1;
};

// The simulated GPIO bank's owner: a POSIX record lock on the shared-memory object
// "<shm_name>.owner" (F_GETLK names the holder's pid; the object is never opened twice here:
// closing a second descriptor would drop the lock). Take it before creating the bank. Throws
// std::runtime_error naming the pid when a live process holds it. A bank left by a process
// that is gone (or made by a test that takes no claim) is not protected and gets replaced.
class GpioBankClaim {
 public:
  explicit GpioBankClaim(const std::string& shm_name);
  ~GpioBankClaim();  // releases and unlinks the owner object
  GpioBankClaim(const GpioBankClaim&) = delete;
  GpioBankClaim& operator=(const GpioBankClaim&) = delete;

 private:
  std::string owner_name_;
  int fd_ = -1;
};

}  // namespace fsae::sim::app
