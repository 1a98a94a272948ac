#include "car/app/app_params.hpp"

namespace fsae::car {

const config::Section<AppParams>& app_section() {
  using P = AppParams;
  static const config::Section<P> section{
      "car.app",
      {
          config::text("control_shm_name", &P::control_shm_name, "/fsae_control", {},
                       "Control segment (vehicle state, operator command and reply rings, maps)"),
          config::text("run_dir_root", &P::run_dir_root, "runs", {},
                       "Where runs are kept: each run makes <root>/<YYYYmmdd-HHMMSS>-<pid>/"),
          // Measured 2026-12-20: a simulator run with every device streaming writes 16 MB/min,
          // 80 % of it the lidar's scans (summary.json reports it). A real Lux with more
          // points may write a few times that: 4000 MB still holds over an hour at 60 MB/min,
          // longer than any event, and leaves most of a 32 GB card for other runs.
          config::real(
              "run_max_mb", &P::run_max_mb, "MB", 1.0, 1e6, 4000.0,
              "Run directory cap: past it recording stops (named warning), the car drives on"),
          // The firmware brakes 300-500 ms after its last command (original-system.md 2.4);
          // 150 ms is three 50 ms frames, so the car brakes within ~0.65 s of a dead loop.
          config::real("writer_stale_after_s", &P::writer_stale_after_s, "s", 0.02, 0.4, 0.15,
                       "A command older than this is not sent to the board (it then brakes)"),
          config::real("startup_timeout_s", &P::startup_timeout_s, "s", 0.1, 120.0, 10.0,
                       "Longest wait for each device's start-up before the run is refused"),
          config::real("watchdog_poll_s", &P::watchdog_poll_s, "s", 0.01, 5.0, 0.1,
                       "How often the watchdog segment is checked for a restarted watchdog"),
          config::real("duration_s", &P::duration_s, "s", 0.0, 1e7, 0.0,
                       "Stop after this long (0: run until SIGINT or SIGTERM)"),
      }};
  return section;
}

}  // namespace fsae::car
