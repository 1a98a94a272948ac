// fsae-bench-run-scans RUN_DIR [REQUESTS]: what the Runs page's lidar scrubber costs on a real
// run directory (operator/run_scans.hpp, as GET /api/runs/ID/scans serves it, without HTTP):
// the first request (the run's index built), then REQUESTS requests at scattered indexes
// (the index cached), in ms per request: median, p95 and max, with the answers' sizes.
// Prints figures; asserts nothing (a benchmark, not a test).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "operator/run_scans.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fsae-bench-run-scans RUN_DIR [REQUESTS]\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const int requests = argc > 2 ? std::atoi(argv[2]) : 200;
  using Clock = std::chrono::steady_clock;
  const auto ms = [](Clock::duration d) {
    return std::chrono::duration<double, std::milli>(d).count();
  };
  fsae::op::RunScans scans;
  try {
    const auto t0 = Clock::now();
    const nlohmann::ordered_json first = scans.scan_blocking(dir, 0);
    const double first_ms = ms(Clock::now() - t0);
    const std::size_t count = first["count"].get<std::size_t>();
    std::vector<double> each;
    std::size_t bytes = 0, points = 0;
    // A stride coprime with most counts scatters the requests over the run, as scrubbing does.
    for (int k = 0; k < requests; ++k) {
      const std::size_t index = (static_cast<std::size_t>(k) * 7919) % count;
      const auto t = Clock::now();
      const nlohmann::ordered_json s = scans.scan_blocking(dir, index);
      each.push_back(ms(Clock::now() - t));
      bytes += s.dump().size();
      points += s["points"].size();
    }
    std::sort(each.begin(), each.end());
    const auto at = [&](double q) {
      return each[static_cast<std::size_t>(q * static_cast<double>(each.size() - 1))];
    };
    std::printf(
        "run-scans: %zu scans; first request (index built) %.1f ms; %d cached requests: median "
        "%.2f ms, p95 %.2f ms, max %.2f ms per scan; %.0f points and %.1f kB of JSON a scan; "
        "index builds %llu\n",
        count, first_ms, requests, at(0.5), at(0.95), each.back(),
        static_cast<double>(points) / requests, static_cast<double>(bytes) / requests / 1e3,
        static_cast<unsigned long long>(scans.builds()));
    // One answer as the page gets it, its points counted rather than listed.
    nlohmann::ordered_json mid = scans.scan_blocking(dir, count / 2);
    mid["points"] = mid["points"].size();
    std::printf("run-scans: scan %zu: %s\n", count / 2, mid.dump().c_str());
  } catch (const fsae::op::ScanRequestError& e) {
    std::fprintf(stderr, "run-scans: %d %s\n", e.status, e.what());
    return 1;
  }
  return 0;
}
