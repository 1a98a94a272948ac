#include "rt/readiness/parse.hpp"

#include <charconv>
#include <sstream>
#include <vector>

namespace fsae::rt::readiness {
namespace {

std::optional<int> parse_cpu(std::string_view s) {
  int v = -1;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size() || v < 0 || v > kMaxCpu) return {};
  return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t at = s.find(sep, start);
    parts.push_back(s.substr(start, at == std::string_view::npos ? at : at - start));
    if (at == std::string_view::npos) return parts;
    start = at + 1;
  }
}

}  // namespace

void append_listed(std::string& list, std::string_view item, std::string_view separator) {
  if (!list.empty()) list.append(separator);
  list.append(item);
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::optional<CpuSet> parse_cpu_list(std::string_view text) {
  text = trim(text);
  CpuSet cpus;
  if (text.empty() || text == "(null)") return cpus;
  for (const std::string_view range : split(text, ',')) {
    const auto dash = range.find('-');
    const auto lo = parse_cpu(range.substr(0, dash));
    const auto hi = dash == std::string_view::npos ? lo : parse_cpu(range.substr(dash + 1));
    if (!lo || !hi || *hi < *lo) return {};
    for (int c = *lo; c <= *hi; ++c) cpus.insert(c);
  }
  return cpus;
}

std::optional<CpuSet> parse_cpu_mask(std::string_view text) {
  text = trim(text);
  if (text.empty()) return {};
  CpuSet cpus;
  int bit = 0;
  // The last group holds CPUs 0-31; read from the right, four bits per hex digit.
  for (auto it = text.rbegin(); it != text.rend(); ++it) {
    if (*it == ',') continue;
    int nibble = 0;
    const char c = *it;
    if (c >= '0' && c <= '9')
      nibble = c - '0';
    else if (c >= 'a' && c <= 'f')
      nibble = c - 'a' + 10;
    else if (c >= 'A' && c <= 'F')
      nibble = c - 'A' + 10;
    else
      return {};
    for (int b = 0; b < 4; ++b) {
      if ((nibble >> b) & 1) {
        if (bit + b > kMaxCpu) return {};
        cpus.insert(bit + b);
      }
    }
    bit += 4;
  }
  return cpus;
}

std::string format_cpu_list(const CpuSet& cpus) {
  if (cpus.empty()) return "none";
  std::ostringstream out;
  for (auto it = cpus.begin(); it != cpus.end();) {
    const int lo = *it;
    int hi = lo;
    while (++it != cpus.end() && *it == hi + 1) ++hi;
    if (lo != *cpus.begin()) out << ',';
    out << lo;
    if (hi != lo) out << '-' << hi;
  }
  return out.str();
}

std::optional<std::string> cmdline_value(std::string_view cmdline, std::string_view key) {
  std::optional<std::string> value;
  for (const std::string_view word : split(trim(cmdline), ' ')) {
    if (word.size() > key.size() && word.substr(0, key.size()) == key && word[key.size()] == '=') {
      value = std::string(word.substr(key.size() + 1));
    }
  }
  return value;
}

std::optional<std::string> bracketed_choice(std::string_view text) {
  const auto open = text.find('[');
  const auto close = text.find(']');
  if (open == std::string_view::npos || close == std::string_view::npos || close < open + 2) {
    return {};
  }
  return std::string(text.substr(open + 1, close - open - 1));
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  text = trim(text);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) return {};
  return v;
}

std::optional<std::int64_t> soft_limit(std::string_view limits_text, std::string_view row_name) {
  for (const std::string_view line : split(limits_text, '\n')) {
    if (line.substr(0, row_name.size()) != row_name) continue;
    const std::string_view rest = trim(line.substr(row_name.size()));
    const std::string_view soft = rest.substr(0, rest.find_first_of(" \t"));
    if (soft == "unlimited") return -1;
    const auto v = parse_integer(soft);
    if (!v || *v < 0) return {};
    return v;
  }
  return {};
}

std::optional<std::uint64_t> effective_capabilities(std::string_view status_text) {
  constexpr std::string_view kRow = "CapEff:";
  for (const std::string_view line : split(status_text, '\n')) {
    if (line.substr(0, kRow.size()) != kRow) continue;
    const std::string_view hex = trim(line.substr(kRow.size()));
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(hex.data(), hex.data() + hex.size(), v, 16);
    if (hex.empty() || ec != std::errc{} || end != hex.data() + hex.size()) return {};
    return v;
  }
  return {};
}

}  // namespace fsae::rt::readiness
