#pragma once
// The [car.app] parameters: the fsae-control job's own settings (the devices, the loop, the
// watchdog link and the cycle have their own sections).

#include <string>

#include "config/params.hpp"

namespace fsae::car {

struct AppParams {
  std::string control_shm_name;
  std::string run_dir_root;
  double run_max_mb;
  double writer_stale_after_s;
  double startup_timeout_s;
  double watchdog_poll_s;
  double duration_s;
};

const config::Section<AppParams>& app_section();

}  // namespace fsae::car
