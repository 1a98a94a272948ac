// fsae-bench-parsers: every wire-protocol parser's decode rate against its device's maximum wire
// rate (issue 3 target >= 50x), messages per second and heap calls per message, in one table.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

#include "config/cli.hpp"
#include "tests/bench/parsers/parser_bench.hpp"

namespace {

struct BenchParams {
  double seconds;
  double target_ratio;
};

const fsae::config::Section<BenchParams>& bench_section() {
  using P = BenchParams;
  static const fsae::config::Section<P> section{
      "bench_parsers",
      {fsae::config::real("seconds", &P::seconds, "s", 0.05, 600.0, 2.0,
                          "Decode time per protocol"),
       // Issue 3: each parser decodes >= 50x faster than its device's maximum wire rate.
       fsae::config::real("target_ratio", &P::target_ratio, "", 1.0, 1e6, 50.0,
                          "Target decode rate over wire rate")}};
  return section;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Parser decode rates against device wire rates"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  std::string json_file;
  bool quick = false;
  app.add_option("--json", json_file, "Also write the figures here as JSON");
  app.add_flag("--quick", quick, "Same as --set bench_parsers.seconds=0.3");
  CLI11_PARSE(app, argc, argv);
  if (quick)
    config_options.overrides.insert(config_options.overrides.begin(), "bench_parsers.seconds=0.3");

  BenchParams params{};
  fsae::config::Loader loader;
  loader.bind(bench_section(), params);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-bench-parsers: %s\n", e.what());
    return 2;
  }

  using fsae::bench::ParserBenchFigures;
  std::vector<ParserBenchFigures> all;
  for (auto* bench : {&fsae::bench::bench_nmea, &fsae::bench::bench_xsens, &fsae::bench::bench_ibeo,
                      &fsae::bench::bench_lowlevel}) {
    all.push_back(bench(params.seconds));
  }
  std::printf("%-9s %14s %14s %10s %12s %10s  %s\n", "protocol", "wire_B_per_s", "decode_MB_s",
              "ratio", "msgs_per_s", "heap/msg", "wire basis, target");
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  bool all_met = true;
  for (const auto& f : all) {
    const bool met = f.ratio_vs_wire() >= params.target_ratio && f.heap_calls_per_message == 0;
    all_met = all_met && met;
    std::printf("%-9s %14.0f %14.1f %10.0f %12.0f %10.3f  %s; >= %.0fx and 0 heap/msg: %s\n",
                f.protocol.c_str(), f.wire_bytes_per_s, f.decode_bytes_per_s / 1e6,
                f.ratio_vs_wire(), f.messages_per_s, f.heap_calls_per_message,
                f.wire_rate_basis.c_str(), params.target_ratio, met ? "met" : "NOT met");
    if (!f.extra.empty()) std::printf("%-9s   %s\n", "", f.extra.dump().c_str());
    out.push_back({{"protocol", f.protocol},
                   {"wire_rate_basis", f.wire_rate_basis},
                   {"wire_bytes_per_s", f.wire_bytes_per_s},
                   {"decode_bytes_per_s", f.decode_bytes_per_s},
                   {"ratio_vs_wire", f.ratio_vs_wire()},
                   {"messages_per_s", f.messages_per_s},
                   {"heap_calls_per_message", f.heap_calls_per_message},
                   {"extra", f.extra}});
  }
  if (!json_file.empty()) std::ofstream(json_file) << out.dump(2) << '\n';
  std::printf("JSON %s\n", out.dump().c_str());
  return all_met ? 0 : 1;
}
