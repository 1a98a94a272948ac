// fsae-mcap RUN_DIR OUT.mcap [--config F] [--set tools.mcap.KEY=V] [--json]: a run directory of
// fsae-control as one MCAP file for Foxglove and Lichtblick (car/mcap/run_export.hpp).
// fsae-mcap check FILE.mcap: reads a file with our strict reader and prints what it holds.
// Exit 0: written (or complete and sound); 1: check found a file cut short; 2: bad input,
// named on stderr (OUT is then left as it was).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "car/mcap/mcap_reader.hpp"
#include "car/mcap/run_export.hpp"
#include "config/cli.hpp"

namespace {

int check(const std::string& file) {
  const fsae::mcap::ReadResult r = fsae::mcap::read_mcap(file);
  nlohmann::ordered_json j = {
      {"complete", r.complete}, {"bytes", r.bytes}, {"chunks", r.chunks}, {"messages", r.messages}};
  if (!r.complete) j["cut_short"] = r.cut_short;
  for (const auto& [id, ch] : r.channels) {
    const auto n = r.channel_messages.find(id);
    j["topics"][ch.topic] = n == r.channel_messages.end() ? 0 : n->second;
  }
  std::cout << j.dump(2) << "\n";
  return r.complete ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fsae-mcap: a run directory as an MCAP file (Foxglove's JSON schemas)"};
  std::string run_dir, out, checked;
  bool json = false;
  fsae::config::CliOptions config_options;
  CLI::App* check_cmd = app.add_subcommand("check", "Read an MCAP file and check every record");
  check_cmd->add_option("FILE", checked, "An MCAP file")->required();
  app.add_option("RUN_DIR", run_dir, "A run directory made by fsae-control");
  app.add_option("OUT", out, "The MCAP file to write (atomically)");
  app.add_flag("--json", json, "Print the figures as JSON");
  fsae::config::add_config_options(app, config_options);
  CLI11_PARSE(app, argc, argv);
  try {
    if (*check_cmd) return check(checked);
    fsae::mcap::ExportParams params{};
    fsae::config::Loader loader;
    loader.bind(fsae::mcap::export_section(), params);
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
    if (run_dir.empty() || out.empty()) {
      std::fprintf(stderr, "fsae-mcap: RUN_DIR and OUT are required (see --help)\n");
      return 2;
    }
    const fsae::mcap::ExportResult r = fsae::mcap::export_run(run_dir, out, params);
    const double mb = static_cast<double>(r.totals.bytes) * 1e-6;
    const double run_mb = static_cast<double>(r.run_dir_bytes) * 1e-6;
    const double mb_per_s = r.seconds > 0 ? mb / r.seconds : 0;
    if (json) {
      nlohmann::ordered_json j = {{"out", out},
                                  {"bytes", r.totals.bytes},
                                  {"run_dir_bytes", r.run_dir_bytes},
                                  {"size_ratio", run_mb > 0 ? mb / run_mb : 0},
                                  {"seconds", r.seconds},
                                  {"mb_per_s", mb_per_s},
                                  {"messages", r.totals.messages},
                                  {"chunks", r.totals.chunks},
                                  {"cycles", r.cycles},
                                  {"events", r.events},
                                  {"datum_known", r.datum_known},
                                  {"points_skipped", r.points_skipped},
                                  {"cut_short", r.cut_short},
                                  {"topics", r.topic_messages}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::printf(
          "fsae-mcap: %s: %llu messages in %llu chunks, %.2f MB (run directory %.2f MB, "
          "%.2fx) in %.3f s, %.1f MB/s\n",
          out.c_str(), static_cast<unsigned long long>(r.totals.messages),
          static_cast<unsigned long long>(r.totals.chunks), mb, run_mb,
          run_mb > 0 ? mb / run_mb : 0, r.seconds, mb_per_s);
      for (const std::string& f : r.cut_short) {
        std::printf("fsae-mcap: %s was cut short: its part record left out\n", f.c_str());
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-mcap: %s\n", e.what());
    return 2;
  }
}
