#pragma once
// The benchmark's closing table: each of our figures beside its target and the paper's
// figure for the same thing (or what the paper shows instead, where it gives no number).

#include <string>
#include <vector>

namespace fsae::bench {

struct SummaryRow {
  std::string what;
  std::string ours;
  std::string target;
  std::string paper;
};

void print_summary(const std::vector<SummaryRow>& rows);

// printf into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace fsae::bench
