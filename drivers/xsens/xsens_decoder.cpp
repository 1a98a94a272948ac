#include "drivers/xsens/xsens_decoder.hpp"

#include <algorithm>
#include <cstdio>

namespace fsae::drivers {
namespace xsens {
namespace {

template <std::size_t N>
nlohmann::ordered_json array_of(const std::array<double, N>& v) {
  auto a = nlohmann::ordered_json::array();
  for (const double x : v) a.push_back(x);
  return a;
}

std::string hex(std::span<const std::uint8_t> bytes) {
  std::string s;
  char b[3];
  for (const std::uint8_t x : bytes) {
    std::snprintf(b, sizeof b, "%02X", x);
    s += b;
  }
  return s;
}

std::uint32_t be32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

class XsensStreamDecoder final : public StreamDecoder {
 public:
  explicit XsensStreamDecoder(const XsensParserConfig& config) : parser_(config) {}

  void feed(std::span<const std::uint8_t> bytes, const JsonSink& emit) override {
    struct Visitor {
      const JsonSink& emit;
      void operator()(const XsensData& d) const { emit(to_json(d)); }
      void operator()(const XsensReply& r) const { emit(to_json(r)); }
      void operator()(const ParseError& e) const {
        nlohmann::ordered_json j;
        j["type"] = "error";
        j["reason"] = e.reason;
        j["offset"] = e.offset;
        emit(j);
      }
    };
    parser_.feed(bytes, Visitor{emit});
  }

  [[nodiscard]] ParserCounters counters() const override { return parser_.counters(); }

 private:
  XsensParser parser_;
};

}  // namespace

nlohmann::ordered_json to_json(const XsensData& d) {
  nlohmann::ordered_json j;
  j["type"] = d.source == DataSource::mtdata2 ? "MTData2" : "MTData";
  j["offset"] = d.stream_offset;
  const XsensPresent& p = d.present;
  if (p.packet_counter) j["packet_counter"] = d.packet_counter;
  if (p.sample_time_fine) j["sample_time_fine"] = d.sample_time_fine;
  if (p.sample_counter) j["sample_counter"] = d.sample_counter;
  if (p.temperature) j["temperature_degc"] = d.temperature_degc;
  if (p.accel) j["accel_mps2"] = array_of(d.accel_mps2);
  if (p.free_accel) j["free_accel_mps2"] = array_of(d.free_accel_mps2);
  if (p.gyro) j["gyro_radps"] = array_of(d.gyro_radps);
  if (p.mag) j["mag_au"] = array_of(d.mag_au);
  if (p.quaternion) j["quaternion"] = array_of(d.quaternion_LS);
  if (p.rotation) {
    auto rows = nlohmann::ordered_json::array();
    for (std::size_t r = 0; r < 3; ++r) {
      rows.push_back({d.R_LS[3 * r], d.R_LS[3 * r + 1], d.R_LS[3 * r + 2]});
    }
    j["R_LS"] = rows;
  }
  if (p.euler) j["euler_deg"] = array_of(d.euler_deg);
  if (p.quaternion || p.rotation || p.euler || p.free_accel) j["frame"] = to_string(d.frame);
  if (p.status_byte) j["status_byte"] = d.status_byte;
  if (p.status_word) j["status_word"] = d.status_word;
  if (d.unknown_packets > 0) j["unknown_packets"] = d.unknown_packets;
  return j;
}

nlohmann::ordered_json to_json(const XsensReply& r) {
  nlohmann::ordered_json j;
  const char* name = mid_name(r.mid);
  j["type"] = name ? name : "unknown";
  j["offset"] = r.stream_offset;
  const std::size_t n = std::min<std::size_t>(r.payload_size, r.payload.size());
  const std::uint8_t* p = r.payload.data();
  if (r.mid == mid::kError && n >= 1) {
    j["code"] = p[0];
    j["text"] = error_code_text(p[0]);
  } else if (r.mid == mid::kDeviceId && n >= 4) {
    j["device_id"] = be32(p);
  } else if (r.mid == mid::ack(mid::kSetOutputConfiguration)) {
    auto outputs = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i + 4 <= n; i += 4) {
      outputs.push_back({{"data_id", p[i] << 8 | p[i + 1]}, {"rate_hz", p[i + 2] << 8 | p[i + 3]}});
    }
    j["outputs"] = outputs;
  } else if (n > 0) {
    j["payload_hex"] = hex(std::span<const std::uint8_t>(p, n));
  }
  if (r.truncated()) j["payload_bytes"] = r.payload_size;
  return j;
}

std::unique_ptr<StreamDecoder> make_xsens_decoder(const XsensParserConfig& config) {
  return std::make_unique<XsensStreamDecoder>(config);
}

}  // namespace xsens

std::unique_ptr<StreamDecoder> make_xsens_decoder() {
  return xsens::make_xsens_decoder(xsens::XsensParserConfig{});
}

}  // namespace fsae::drivers
