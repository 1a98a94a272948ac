#pragma once
// The command ring has one producer (and the reply ring one consumer), across processes: a
// sender holds an exclusive flock on a lock file for one command and its reply, never a lock
// in shared memory (a process dying holding it would wedge the car's link). The file also keeps
// the last seq sent, so seqs increase across senders and invocations. Each CommandLock opens
// the file itself, so two threads of one process exclude each other too (flock is per open
// file description).

#include <cstdint>
#include <string>

namespace fsae::car::client {

// "<tmp>/fsae-ctl_fsae_control.lock" for "/fsae_control": the same file for every sender.
[[nodiscard]] std::string default_lock_file(const std::string& control_shm_name);

class CommandLock {
 public:
  // Blocking: waits up to wait_s for another sender; throws std::runtime_error naming the file.
  CommandLock(const std::string& path, double wait_s);
  ~CommandLock();  // closing releases the flock
  CommandLock(const CommandLock&) = delete;
  CommandLock& operator=(const CommandLock&) = delete;

  // The seq after the last one sent through this lock file (stored before it is returned).
  [[nodiscard]] std::uint32_t next_seq();

 private:
  int fd_ = -1;
};

}  // namespace fsae::car::client
