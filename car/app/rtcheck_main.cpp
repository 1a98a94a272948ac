// fsae-rtcheck: is this PC ready for real-time work? One line per item with its fix, then the
// verdict (rt/readiness/readiness.hpp).
//   fsae-rtcheck [--root DIR] [--config F] [--set K=V]... [--json]
// Exit 0 when ready, 1 when not, 2 on bad usage or a bad config. It reads fsae-control's own
// config (every section fsae-control binds, so the car's file loads unchanged): loop.cpu,
// loop.fifo_priority, loop.lock_memory and the three serial devices' paths.
// Run it as the service runs (same user, same limits): from a login shell RLIMIT_RTPRIO and
// RLIMIT_MEMLOCK are the shell's, not the unit's LimitRTPRIO= / LimitMEMLOCK=.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "car/app/control_job.hpp"
#include "config/cli.hpp"
#include "rt/readiness/readiness.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fsae-rtcheck: is this PC ready for real-time work"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  std::string root;
  bool json = false;
  app.add_option("--root", root, "Read DIR/proc and DIR/sys (same as --set rtcheck.root=DIR)");
  app.add_flag("--json", json,
               R"(Print {"verdict":"ready"|"not_ready","items":[{"name","ok","detail","fix"}]})");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fsae-rtcheck: %s (see --help)\n", e.what());
    return 2;
  }

  fsae::config::Loader loader;
  fsae::rt::LoopParams loop{};
  fsae::car::LoopOnlyParams loop_only{};
  fsae::car::JobSettings job{};
  fsae::car::bind_control_sections(loader, loop, loop_only, job, true);
  if (!root.empty()) config_options.overrides.push_back("rtcheck.root=" + root);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-rtcheck: %s\n", e.what());
    return 2;
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(job.rtcheck.root, ec)) {
    std::fprintf(stderr, "fsae-rtcheck: rtcheck.root '%s' is not a directory\n",
                 job.rtcheck.root.c_str());
    return 2;
  }
  job.loop = loop;
  job.devices.endpoints =
      fsae::car::endpoints_from_config(job.devices.links, job.devices.lowlevel, job.devices.ibeo);

  const fsae::rt::ReadinessReport report =
      fsae::rt::check_readiness(fsae::car::readiness_inputs(job));
  std::cout << (json ? fsae::rt::format_report_json(report) + "\n"
                     : fsae::rt::format_report_text(report));
  return report.ready() ? 0 : 1;
}
