#include "rt/histogram_file.hpp"

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fsae::rt {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, int line, const std::string& what) {
  throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
}

// "# Max Latencies: 00068" -> 68 (cyclictest prints one value per thread; we read the first).
bool read_comment_value(const std::string& line, const std::string& key, long long& value) {
  const auto pos = line.find(key);
  if (pos == std::string::npos) return false;
  std::istringstream in(line.substr(pos + key.size()));
  return static_cast<bool>(in >> value);
}

}  // namespace

std::string format_histogram_file(const LatencyHistogram& histogram) {
  std::ostringstream out;
  const auto b = histogram.buckets();
  out << "# Histogram\n";
  for (std::size_t i = 0; i + 1 < b.size(); ++i) {
    if (b[i] != 0) out << i << ' ' << b[i] << '\n';
  }
  const LatencySummary s = histogram.summary();
  out << "# Total: " << s.count << '\n';
  out << "# Min Latencies: " << static_cast<long long>(s.min_us) << '\n';
  out << "# Max Latencies: " << static_cast<long long>(s.max_us) << '\n';
  out << "# Histogram Overflows: " << s.overflows << '\n';
  return out.str();
}

void read_histogram_file(const std::filesystem::path& path, LatencyHistogram& into) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  LatencyHistogram local(into.bound_us());
  long long min_us = -1;
  long long max_us = -1;
  long long overflows = 0;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    if (line[0] == '#') {
      long long v = 0;
      if (read_comment_value(line, "Min Latencies:", v)) min_us = v;
      if (read_comment_value(line, "Max Latencies:", v)) max_us = v;
      if (read_comment_value(line, "Histogram Overflows:", v)) overflows = v;
      continue;
    }
    std::istringstream fields(line);
    long long bucket = 0;
    long long count = 0;
    if (!(fields >> bucket >> count) || bucket < 0 || count < 0) {
      fail(path, line_no, "expected 'BUCKET_US COUNT', got '" + line + "'");
    }
    std::string extra;
    if (fields >> extra) fail(path, line_no, "more than one histogram column (use -t1)");
    if (bucket > std::numeric_limits<std::uint32_t>::max()) fail(path, line_no, "bucket too large");
    local.add_bucket_count(static_cast<std::uint32_t>(bucket), static_cast<std::uint64_t>(count));
  }
  if (overflows > 0)
    local.add_bucket_count(local.bound_us(), static_cast<std::uint64_t>(overflows));
  if (local.count() > 0 && min_us >= 0 && max_us >= min_us) {
    local.set_exact_extremes_ns(min_us * 1000, max_us * 1000);
  }
  into.merge(local);
}

}  // namespace fsae::rt
