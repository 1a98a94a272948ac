#pragma once
// Simulated GPIO in POSIX shared memory: a fixed bank of lines that fsae-sim (or a test) owns
// as the "hardware side" and our processes request through SimChip, exactly as they would a
// real chip. No locks in shared memory (a process that dies holding one wedges the others,
// ipc/shm_segment.hpp): every mutable field is an atomic word, and a line is claimed by a
// compare-and-swap of its owner pid.
//
// Levels are physical (what a voltmeter on the line would show). SimChip applies its
// request's active_low, and publishes it, so the hardware side can read either.

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "drivers/gpio/gpio.hpp"
#include "ipc/shm_segment.hpp"

namespace fsae::drivers::gpio {

inline constexpr std::size_t kSimMaxLines = 64;      // enough for the PIC's 11 lines and more
inline constexpr std::size_t kSimNameBytes = 32;     // gpiod's line names are 32 bytes too
inline constexpr std::size_t kSimConsumerWords = 4;  // 32 bytes of consumer label

struct SimLine {
  // Written by the creator before the segment is published, never after.
  std::array<char, kSimNameBytes> name;
  // Mutable, atomics only.
  std::atomic<std::uint32_t> level;       // physical: 0 low, 1 high
  std::atomic<std::uint32_t> direction;   // Direction, as set by the current requester
  std::atomic<std::uint32_t> active_low;  // 1 if the requester asked for active-low
  std::atomic<std::int32_t> owner_pid;    // the "requested by" flag: 0 = free
  std::atomic<std::uint64_t> changes;     // +1 at every level change, from either side
  std::array<std::atomic<std::uint64_t>, kSimConsumerWords> consumer;  // diagnostics
};

struct SimBank {
  static constexpr std::uint32_t kLayoutVersion = 1;
  // Runs in place before the segment is published. Precondition (checked by
  // SimHardware::create): names are valid.
  explicit SimBank(std::span<const std::string> names) noexcept;
  std::uint32_t line_count;  // written before publish
  std::array<SimLine, kSimMaxLines> lines;
};
static_assert(std::atomic<std::uint64_t>::is_always_lock_free);
static_assert(std::atomic<std::int32_t>::is_always_lock_free);
static_assert(std::is_standard_layout_v<SimBank> && std::is_trivially_destructible_v<SimBank>);

// One line as the hardware side sees it.
struct SimLineState {
  bool requested = false;
  Direction direction = Direction::input;
  bool active_low = false;
  bool level = false;  // physical
  std::uint64_t changes = 0;
  std::int32_t owner_pid = 0;
};

// The hardware side: creates the bank (fsae-sim) or attaches to it (a test's other process).
class SimHardware {
 public:
  // Start-up: may block, allocates, throws GpioError. Line i gets line_names[i] (at most
  // kSimMaxLines, each shorter than kSimNameBytes, unique, non-empty); every line starts
  // low, free, input. Replaces a stale segment of the same name.
  [[nodiscard]] static SimHardware create(const std::string& shm_name,
                                          std::span<const std::string> line_names);
  // Blocking up to wait_for, like ipc::ShmObject::attach.
  [[nodiscard]] static SimHardware attach(const std::string& shm_name,
                                          std::chrono::milliseconds wait_for = {});
  // Unlinks the name (existing mappings stay valid); false if there was none.
  static bool remove(const std::string& shm_name);

  [[nodiscard]] std::size_t line_count() const noexcept { return bank_->line_count; }
  [[nodiscard]] std::optional<std::size_t> find(std::string_view line_name) const noexcept;

  // Non-blocking, allocation-free. An offset past line_count() reads as a free, low input.
  [[nodiscard]] bool level(std::size_t offset) const noexcept;
  [[nodiscard]] SimLineState state(std::size_t offset) const noexcept;
  // Logical value as the requester sees it (level XOR active_low).
  [[nodiscard]] bool active(std::size_t offset) const noexcept;
  // Drives an input (or a line nobody has requested yet) to a physical level. False for an
  // offset out of range or a line requested as an output (our side owns that wire).
  [[nodiscard]] bool drive(std::size_t offset, bool level) noexcept;

 private:
  explicit SimHardware(ipc::ShmObject<SimBank> bank) : bank_(std::move(bank)) {}
  ipc::ShmObject<SimBank> bank_;
};

// Our side: a chip backed by the bank. request() looks lines up by the bank's names or by
// offset; set()/get() are single atomic operations.
class SimChip final : public GpioChip {
 public:
  // Start-up: attaches (blocking up to wait_for), throws GpioError naming the segment.
  explicit SimChip(const std::string& shm_name, std::chrono::milliseconds wait_for = {});
  ~SimChip() override;  // releases the lines it requested

  [[nodiscard]] LineHandle request(const LineRequest& request) override;
  [[nodiscard]] bool set(LineHandle line, bool active) noexcept override;
  [[nodiscard]] std::optional<bool> get(LineHandle line) noexcept override;
  [[nodiscard]] const std::string& name() const noexcept override { return name_; }

 private:
  struct Held {
    SimLine* line;
    bool active_low;
    Direction direction;
  };
  std::string name_;
  ipc::ShmObject<SimBank> bank_;
  std::vector<Held> held_;  // filled by request(), only read afterwards
};

}  // namespace fsae::drivers::gpio
