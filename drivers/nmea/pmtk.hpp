#pragma once
// MediaTek PMTK command builders (protocols.md §3.6). Each returns the complete sentence with
// its checksum and CR LF in a fixed buffer, or nullopt for an argument the chip rejects.
// Acknowledgements ($PMTK001) are decoded by the Parser as PmtkAck.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace fsae::drivers::nmea {

struct PmtkCommand {
  std::array<char, 96> text{};
  std::size_t size = 0;
  [[nodiscard]] std::string_view view() const noexcept { return {text.data(), size}; }
};

// "$<body>*HH\r\n" for any body; the building block of the commands below.
[[nodiscard]] PmtkCommand pmtk_sentence(std::string_view body) noexcept;

inline constexpr int kMinUpdateIntervalMs = 100;    // 10 Hz, the MTK maximum rate
inline constexpr int kMaxUpdateIntervalMs = 10000;  // 0.1 Hz

// $PMTK220,<ms>: fix and NMEA output interval, 100..10000 ms (200 = 5 Hz, what the car used).
[[nodiscard]] std::optional<PmtkCommand> pmtk220_update_interval(int interval_ms) noexcept;

// $PMTK251,<baud>: 0 (= default 9600), 4800, 9600, 14400, 19200, 38400, 57600 or 115200.
[[nodiscard]] std::optional<PmtkCommand> pmtk251_baud(int baud) noexcept;

// $PMTK314 output divisors: 0 off, 1 every fix .. 5 every 5th fix. Slots 8-16 (reserved and
// MTK-internal) are always written as 0.
struct SentenceRates {
  std::uint8_t gll = 0;   // slot 0
  std::uint8_t rmc = 0;   // 1
  std::uint8_t vtg = 0;   // 2
  std::uint8_t gga = 0;   // 3
  std::uint8_t gsa = 0;   // 4
  std::uint8_t gsv = 0;   // 5
  std::uint8_t grs = 0;   // 6
  std::uint8_t gst = 0;   // 7
  std::uint8_t zda = 0;   // 17
  std::uint8_t mchn = 0;  // 18
};
[[nodiscard]] std::optional<PmtkCommand> pmtk314_sentence_output(
    const SentenceRates& rates) noexcept;

// $PMTK314,-1: restore the firmware's default sentence selection.
[[nodiscard]] PmtkCommand pmtk314_restore_defaults() noexcept;

}  // namespace fsae::drivers::nmea
