#pragma once
// `fsae-control ctl WORDS...`: one operator command through the control segment. Writes one
// OperatorCommand into the command ring, waits (bounded) for the reply with its seq and prints
// it; `status` prints the vehicle state as JSON; `load-map FILE` reads and validates the file
// first, writes it into the slot the car is not driving and sends load_map. The ring has one
// producer, so invocations are serialised with flock on a lock file (never a lock in shared
// memory); the lock file also keeps the last seq, so seqs increase across invocations
// (car/client: the same client fsae-operator uses).
// Exit codes: 0 accepted, 1 refused (reason printed), 2 no car or bad usage.

#include <iosfwd>
#include <span>
#include <string>

namespace fsae::car {

struct CtlOptions {
  std::string control_shm_name = "/fsae_control";
  double reply_timeout_s = 2.0;
  std::string lock_file;  // "" = <tmp>/fsae-ctl<shm name>.lock
};

int run_ctl_blocking(const CtlOptions& options, std::span<const std::string> words,
                     std::ostream& out, std::ostream& err);

}  // namespace fsae::car
