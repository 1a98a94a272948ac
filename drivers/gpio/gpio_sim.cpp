#include "drivers/gpio/gpio_sim.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

namespace fsae::drivers::gpio {
namespace {

std::string_view name_of(const SimLine& line) {
  return {line.name.data(), strnlen(line.name.data(), line.name.size())};
}

void store_consumer(SimLine& line, std::string_view consumer) {
  for (std::size_t w = 0; w < kSimConsumerWords; ++w) {
    std::uint64_t word = 0;
    for (std::size_t b = 0; b < 8; ++b) {
      const std::size_t i = w * 8 + b;
      const auto c = i < consumer.size() ? static_cast<unsigned char>(consumer[i]) : 0U;
      word |= static_cast<std::uint64_t>(c) << (8 * b);
    }
    line.consumer[w].store(word, std::memory_order_relaxed);
  }
}

std::string load_consumer(const SimLine& line) {
  std::string out;
  for (const auto& word : line.consumer) {
    const std::uint64_t v = word.load(std::memory_order_relaxed);
    for (std::size_t b = 0; b < 8; ++b) {
      const auto c = static_cast<char>((v >> (8 * b)) & 0xffU);
      if (c == 0) return out;
      out += c;
    }
  }
  return out;
}

// A claim left by a process that no longer exists may be taken over (fsae-control crashed and
// restarts; the watchdog will have tripped already).
bool owner_is_gone(std::int32_t pid) {
  return pid > 0 && ::kill(pid, 0) == -1 && errno == ESRCH;
}

void set_level(SimLine& line, bool level) noexcept {
  const std::uint32_t v = level ? 1U : 0U;
  if (line.level.exchange(v, std::memory_order_acq_rel) != v) {
    line.changes.fetch_add(1, std::memory_order_acq_rel);
  }
}

}  // namespace

SimBank::SimBank(std::span<const std::string> names) noexcept
    : line_count(static_cast<std::uint32_t>(names.size())), lines{} {
  for (std::size_t i = 0; i < names.size() && i < kSimMaxLines; ++i) {
    std::copy_n(names[i].begin(), std::min(names[i].size(), kSimNameBytes - 1),
                lines[i].name.begin());
  }
}

SimHardware SimHardware::create(const std::string& shm_name,
                                std::span<const std::string> line_names) {
  const std::string where = "sim gpio '" + shm_name + "': ";
  if (line_names.size() > kSimMaxLines) {
    throw GpioError(where + std::to_string(line_names.size()) + " lines, at most " +
                    std::to_string(kSimMaxLines));
  }
  for (std::size_t i = 0; i < line_names.size(); ++i) {
    const std::string& n = line_names[i];
    if (n.empty() || n.size() >= kSimNameBytes) {
      throw GpioError(where + "line " + std::to_string(i) + ": name must be 1 to " +
                      std::to_string(kSimNameBytes - 1) + " characters");
    }
    if (std::find(line_names.begin(), line_names.begin() + static_cast<std::ptrdiff_t>(i), n) !=
        line_names.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw GpioError(where + "line name '" + n + "' given twice");
    }
  }
  try {
    return SimHardware(
        ipc::ShmObject<SimBank>::create(shm_name, ipc::IfExists::replace, line_names));
  } catch (const ipc::ShmError& e) {
    throw GpioError(where + e.what());
  }
}

SimHardware SimHardware::attach(const std::string& shm_name, std::chrono::milliseconds wait_for) {
  try {
    return SimHardware(ipc::ShmObject<SimBank>::attach(shm_name, wait_for));
  } catch (const ipc::ShmError& e) {
    throw GpioError("sim gpio '" + shm_name + "': " + e.what());
  }
}

bool SimHardware::remove(const std::string& shm_name) {
  return ipc::ShmSegment::remove(shm_name);
}

std::optional<std::size_t> SimHardware::find(std::string_view line_name) const noexcept {
  for (std::size_t i = 0; i < line_count(); ++i) {
    if (name_of(bank_->lines[i]) == line_name) return i;
  }
  return std::nullopt;
}

bool SimHardware::level(std::size_t offset) const noexcept {
  return state(offset).level;
}

SimLineState SimHardware::state(std::size_t offset) const noexcept {
  SimLineState s;
  if (offset >= line_count()) return s;
  const SimLine& l = bank_->lines[offset];
  s.owner_pid = l.owner_pid.load(std::memory_order_acquire);
  s.requested = s.owner_pid != 0;
  s.direction = static_cast<Direction>(l.direction.load(std::memory_order_acquire));
  s.active_low = l.active_low.load(std::memory_order_acquire) != 0;
  s.level = l.level.load(std::memory_order_acquire) != 0;
  s.changes = l.changes.load(std::memory_order_acquire);
  return s;
}

bool SimHardware::active(std::size_t offset) const noexcept {
  const SimLineState s = state(offset);
  return s.level != s.active_low;
}

bool SimHardware::drive(std::size_t offset, bool level) noexcept {
  if (offset >= line_count()) return false;
  SimLine& l = bank_->lines[offset];
  if (l.owner_pid.load(std::memory_order_acquire) != 0 &&
      l.direction.load(std::memory_order_acquire) ==
          static_cast<std::uint32_t>(Direction::output)) {
    return false;
  }
  set_level(l, level);
  return true;
}

SimChip::SimChip(const std::string& shm_name, std::chrono::milliseconds wait_for)
    : name_("sim:" + shm_name), bank_([&] {
        try {
          return ipc::ShmObject<SimBank>::attach(shm_name, wait_for);
        } catch (const ipc::ShmError& e) {
          throw GpioError("gpio chip '" + name_ + "': cannot open: " + e.what());
        }
      }()) {
  held_.reserve(kSimMaxLines);  // request() then never reallocates under a reader
}

SimChip::~SimChip() {
  const auto me = static_cast<std::int32_t>(::getpid());
  for (const Held& h : held_) {
    std::int32_t expected = me;
    h.line->owner_pid.compare_exchange_strong(expected, 0, std::memory_order_acq_rel);
  }
}

LineHandle SimChip::request(const LineRequest& request) {
  SimBank& bank = *bank_;
  std::size_t offset = 0;
  std::string what;
  if (!request.line_name.empty()) {
    what = "line '" + request.line_name + "'";
    std::size_t i = 0;
    while (i < bank.line_count && name_of(bank.lines[i]) != request.line_name) ++i;
    if (i == bank.line_count) throw GpioError("gpio chip '" + name_ + "': no " + what);
    offset = i;
  } else {
    what = "line offset " + std::to_string(request.offset);
    if (request.offset < 0 || static_cast<std::size_t>(request.offset) >= bank.line_count) {
      throw GpioError("gpio chip '" + name_ + "': no " + what + " (the bank has " +
                      std::to_string(bank.line_count) + " lines)");
    }
    offset = static_cast<std::size_t>(request.offset);
  }
  SimLine& line = bank.lines[offset];
  const auto me = static_cast<std::int32_t>(::getpid());
  std::int32_t owner = 0;
  while (!line.owner_pid.compare_exchange_strong(owner, me, std::memory_order_acq_rel)) {
    if (owner == me || !owner_is_gone(owner)) {
      throw GpioError("gpio chip '" + name_ + "': " + what + " already requested by pid " +
                      std::to_string(owner) + " ('" + load_consumer(line) + "')");
    }
    // owner now holds the dead pid: try again to swap it for ours.
  }
  store_consumer(line, request.consumer);
  line.active_low.store(request.active_low ? 1U : 0U, std::memory_order_release);
  if (request.direction == Direction::output) {
    set_level(line, request.initial_active != request.active_low);
  }
  line.direction.store(static_cast<std::uint32_t>(request.direction), std::memory_order_release);
  held_.push_back({&line, request.active_low, request.direction});
  return LineHandle{static_cast<std::uint32_t>(held_.size() - 1)};
}

bool SimChip::set(LineHandle line, bool active) noexcept {
  if (line.index >= held_.size()) return false;
  const Held& h = held_[line.index];
  if (h.direction != Direction::output) return false;
  set_level(*h.line, active != h.active_low);
  return true;
}

std::optional<bool> SimChip::get(LineHandle line) noexcept {
  if (line.index >= held_.size()) return std::nullopt;
  const Held& h = held_[line.index];
  return (h.line->level.load(std::memory_order_acquire) != 0) != h.active_low;
}

}  // namespace fsae::drivers::gpio
