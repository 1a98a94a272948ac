// fsae-decode nmea|xsens|ibeo|lowlevel FILE|- : decodes a raw byte stream, or a capture file
// (drivers/capture/capture_format.hpp, recognised by its header), into JSON lines, one per
// message or error, and a last line with the parser's counters.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <vector>

#include "config/cli.hpp"
#include "drivers/capture/capture_format.hpp"
#include "drivers/stream_decoder.hpp"
#include "drivers/xsens/xsens_decoder.hpp"
#include "drivers/xsens/xsens_params.hpp"

namespace {

struct DecodeParams {
  int64_t chunk_bytes;
};

const fsae::config::Section<DecodeParams>& decode_section() {
  static const fsae::config::Section<DecodeParams> section{
      "decode",
      {fsae::config::integer("chunk_bytes", &DecodeParams::chunk_bytes, "B", 1, 1 << 20, 4096,
                             "Bytes fed to the parser per call (small values test split frames)")}};
  return section;
}

// A capture records the set-up its device was configured with: the Xsens legacy MTData layout
// (which the stream does not describe) is taken from it, so any layout decodes.
std::unique_ptr<fsae::drivers::StreamDecoder> make_decoder(const std::string& protocol,
                                                           const std::string& setup_toml,
                                                           const std::string& source) {
  if (protocol == "nmea") return fsae::drivers::make_nmea_decoder();
  if (protocol == "xsens") {
    if (setup_toml.empty()) return fsae::drivers::make_xsens_decoder();
    namespace xs = fsae::drivers::xsens;
    xs::XsensParams params{};
    fsae::config::Loader loader;
    loader.bind(xs::xsens_params(), params);
    loader.load_string(setup_toml, source + " (set-up in the capture header)");
    return xs::make_xsens_decoder(xs::make_parser_config(params));
  }
  if (protocol == "ibeo") return fsae::drivers::make_ibeo_decoder();
  if (protocol == "lowlevel") return fsae::drivers::make_lowlevel_decoder();
  return nullptr;
}

void feed_chunked(fsae::drivers::StreamDecoder& decoder, std::span<const std::uint8_t> bytes,
                  std::size_t chunk, const fsae::drivers::JsonSink& emit) {
  for (std::size_t at = 0; at < bytes.size(); at += chunk) {
    decoder.feed(bytes.subspan(at, std::min(chunk, bytes.size() - at)), emit);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Decode a raw device byte stream or capture into JSON lines"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  std::string protocol;
  std::string input;
  app.add_option("protocol", protocol, "nmea, xsens, ibeo or lowlevel")
      ->check(CLI::IsMember({"nmea", "xsens", "ibeo", "lowlevel"}));
  app.add_option("input", input, "A file, or - for standard input");
  CLI11_PARSE(app, argc, argv);

  DecodeParams params{};
  fsae::config::Loader loader;
  loader.bind(decode_section(), params);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-decode: %s\n", e.what());
    return 2;
  }
  if (protocol.empty() || input.empty()) {
    std::fprintf(stderr, "fsae-decode: usage: fsae-decode nmea|xsens|ibeo|lowlevel FILE|-\n");
    return 2;
  }
  const auto chunk = static_cast<std::size_t>(params.chunk_bytes);
  const fsae::drivers::JsonSink emit = [](const nlohmann::ordered_json& j) {
    std::cout << j.dump() << '\n';
  };
  try {
    std::vector<std::uint8_t> data;
    if (input == "-") {
      data.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    } else {
      std::ifstream in(input, std::ios::binary);
      if (!in) throw std::runtime_error(input + ": cannot open");
      data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    nlohmann::ordered_json last = {{"type", "counters"}};
    const bool capture = input != "-" && fsae::drivers::looks_like_capture(data);
    const std::string setup =
        capture ? fsae::drivers::read_capture_header(input).setup_toml : std::string();
    auto decoder = make_decoder(protocol, setup, input);
    if (capture) {
      const auto summary = fsae::drivers::read_capture(
          input, [&](std::int64_t, std::span<const std::uint8_t> bytes) {
            feed_chunked(*decoder, bytes, chunk, emit);
          });
      last["capture_device"] = summary.device_name;
      last["capture_records"] = summary.records;
      last["capture_truncated"] = summary.truncated;
      last["capture_version"] = summary.version;
      last["capture_setup_bytes"] = summary.setup_toml.size();
    } else {
      feed_chunked(*decoder, data, chunk, emit);
    }
    const fsae::drivers::ParserCounters c = decoder->counters();
    last["bytes"] = c.bytes;
    last["frames"] = c.frames;
    last["checksum_errors"] = c.checksum_errors;
    last["resyncs"] = c.resyncs;
    last["discarded_bytes"] = c.discarded_bytes;
    last["malformed"] = c.malformed;
    last["oversized"] = c.oversized;
    last["unknown"] = c.unknown;
    std::cout << last.dump() << '\n';
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-decode: %s\n", e.what());
    return 1;
  }
  return 0;
}
