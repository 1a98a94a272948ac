#include "tests/bench/estimation/summary.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace fsae::bench {

std::string format(const char* fmt, ...) {
  char buf[256];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

void print_summary(const std::vector<SummaryRow>& rows) {
  std::size_t w_what = 4, w_ours = 4, w_target = 6;
  for (const SummaryRow& r : rows) {
    w_what = std::max(w_what, r.what.size());
    w_ours = std::max(w_ours, r.ours.size());
    w_target = std::max(w_target, r.target.size());
  }
  const auto line = [&](const std::string& a, const std::string& b, const std::string& c,
                        const std::string& d) {
    std::printf("  %-*s  %-*s  %-*s  %s\n", static_cast<int>(w_what), a.c_str(),
                static_cast<int>(w_ours), b.c_str(), static_cast<int>(w_target), c.c_str(),
                d.c_str());
  };
  std::printf("\nSummary: ours, the issue's target, the paper's figure\n");
  line("figure", "ours", "target", "paper");
  for (const SummaryRow& r : rows) line(r.what, r.ours, r.target, r.paper);
}

}  // namespace fsae::bench
