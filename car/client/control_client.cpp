#include "car/client/control_client.hpp"

#include <cmath>
#include <thread>

#include "car/client/command_lock.hpp"
#include "rt/clock.hpp"

namespace fsae::car::client {

ControlClient::ControlClient(const std::string& shm_name, const std::string& lock_file,
                             std::chrono::milliseconds attach_wait)
    : shm_name_(shm_name),
      lock_file_(lock_file.empty() ? default_lock_file(shm_name) : lock_file),
      shm_(ipc::ShmObject<msg::ControlShm>::attach(shm_name, attach_wait)) {}

bool ControlClient::try_read_state(msg::VehicleState& out) const {
  return !shm_->state.never_written() && shm_->state.try_load(out);
}

bool ControlClient::try_read_scan(msg::ScanSnapshot& out) const {
  return !shm_->scan.never_written() && shm_->scan.try_load(out);
}

CommandOutcome ControlClient::send_blocking(msg::OperatorCommand c, double timeout_s) {
  CommandLock lock(lock_file_, timeout_s);
  c.seq = lock.next_seq();
  return send_locked(c, timeout_s);
}

CommandOutcome ControlClient::load_map_blocking(const msg::Map& map, double timeout_s) {
  CommandLock lock(lock_file_, timeout_s);
  msg::OperatorCommand c{};
  c.kind = static_cast<std::uint8_t>(msg::OperatorCommandKind::load_map);
  c.seq = lock.next_seq();
  msg::VehicleState state{};
  const std::uint32_t loaded = try_read_state(state) ? state.map_generation : 0;
  c.map_generation = loaded + 1;
  c.map_slot = c.map_generation % 2;
  shm_->map_slots[c.map_slot] = map;
  return send_locked(c, timeout_s);
}

CommandOutcome ControlClient::send_locked(msg::OperatorCommand& c, double timeout_s) {
  c.version = msg::OperatorCommand::kVersion;
  CommandOutcome outcome;
  outcome.seq = c.seq;
  // Replies to earlier senders that gave up waiting are still in the ring: skip them.
  msg::OperatorReply reply{};
  while (shm_->replies.try_pop(reply)) {
  }
  c.sent_ns = rt::monotonic_now_ns();
  if (!shm_->commands.try_push(c)) {
    outcome.kind = CommandOutcome::Kind::ring_full;
    return outcome;
  }
  const std::int64_t deadline = c.sent_ns + std::llround(timeout_s * 1e9);
  while (rt::monotonic_now_ns() < deadline) {
    while (shm_->replies.try_pop(reply)) {
      if (reply.seq != c.seq) continue;
      reply.text[msg::OperatorReply::kTextBytes - 1] = '\0';
      outcome.kind = CommandOutcome::Kind::answered;
      outcome.reply = reply;
      return outcome;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  outcome.kind = CommandOutcome::Kind::timed_out;
  return outcome;
}

SafetyClient::SafetyClient(const std::string& shm_name, std::chrono::milliseconds attach_wait)
    : shm_name_(shm_name), shm_(ipc::ShmObject<msg::SafetyShm>::attach(shm_name, attach_wait)) {}

bool SafetyClient::try_read_status(msg::WatchdogStatus& out) const {
  return !shm_->watchdog.never_written() && shm_->watchdog.try_load(out);
}

}  // namespace fsae::car::client
