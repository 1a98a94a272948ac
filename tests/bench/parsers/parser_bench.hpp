#pragma once
// One function per protocol, each in its own <proto>_bench.cpp; fsae-bench-parsers calls them
// all and prints one table. Each decodes a realistic byte stream (built in memory, fixed seed)
// repeatedly for about `seconds`, single-threaded, and reports against its device's maximum
// wire rate (issue 3 target: decode >= 50x the wire rate; heap calls per message 0).

#include <nlohmann/json.hpp>
#include <string>

namespace fsae::bench {

struct ParserBenchFigures {
  std::string protocol;           // "nmea", "xsens", "ibeo", "lowlevel"
  std::string wire_rate_basis;    // how the wire rate was derived, e.g. "115200 baud 8N1"
  double wire_bytes_per_s = 0;    // the device's maximum wire rate
  double decode_bytes_per_s = 0;  // measured decode rate
  double messages_per_s = 0;
  double heap_calls_per_message = 0;  // measured after warm-up with the alloc guard counters
  nlohmann::ordered_json extra;  // protocol-specific figures, e.g. {"scan_2000_points_us_p50":..}
  [[nodiscard]] double ratio_vs_wire() const {
    return wire_bytes_per_s > 0 ? decode_bytes_per_s / wire_bytes_per_s : 0;
  }
};

ParserBenchFigures bench_nmea(double seconds);
ParserBenchFigures bench_xsens(double seconds);
ParserBenchFigures bench_ibeo(double seconds);
ParserBenchFigures bench_lowlevel(double seconds);

}  // namespace fsae::bench
