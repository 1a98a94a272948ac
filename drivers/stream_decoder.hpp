#pragma once
// The non-real-time face of a parser, for fsae-decode and capture replay: bytes in, one JSON
// object per message or error out. Each protocol folder provides a make_*_decoder() in its
// <proto>_decoder.cpp. May allocate: never used in a reader thread or the loop.

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string_view>

#include "drivers/parser_counters.hpp"

namespace fsae::drivers {

using JsonSink = std::function<void(const nlohmann::ordered_json&)>;

class StreamDecoder {
 public:
  virtual ~StreamDecoder() = default;
  // Feeds the next bytes of the stream; emits each decoded message as
  // {"type":"RMC",...fields with units in their names...} and each error as
  // {"type":"error","reason":"bad checksum","offset":N} (N = stream offset of the frame start).
  virtual void feed(std::span<const std::uint8_t> bytes, const JsonSink& emit) = 0;
  [[nodiscard]] virtual ParserCounters counters() const = 0;
};

std::unique_ptr<StreamDecoder> make_nmea_decoder();
std::unique_ptr<StreamDecoder> make_xsens_decoder();
std::unique_ptr<StreamDecoder> make_ibeo_decoder();
std::unique_ptr<StreamDecoder> make_lowlevel_decoder();

}  // namespace fsae::drivers
