// fsae-replay RUN_DIR [--json]: replays a run directory of fsae-control through the same
// parsers and control cycle and checks every cycle's outputs bit for bit (car/replay).
// Exit 0: every cycle identical; 1: a cycle differs (the first is named); 2: not a usable run.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "car/replay/replay.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fsae-replay: replay a run directory and compare every cycle bit for bit"};
  std::string dir;
  bool json = false;
  app.add_option("RUN_DIR", dir, "A run directory made by fsae-control")->required();
  app.add_flag("--json", json, "Print the result as JSON");
  CLI11_PARSE(app, argc, argv);
  try {
    const fsae::car::ReplayResult r = fsae::car::replay_run(dir);
    if (json) {
      std::cout << fsae::car::to_json(r).dump(2) << "\n";
    } else {
      std::cout << fsae::car::describe(r) << "\n";
    }
    return r.identical ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-replay: %s\n", e.what());
    return 2;
  }
}
