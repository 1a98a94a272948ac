#pragma once
// Reads a systemd unit file the way the tests need it: the [Service] keys, and ExecStart split
// into argv as the service manager would (our units use no quoting or specifiers: refused).
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace fsae::deploy::test {

// The keys of one section ("[Service]", "[Unit]"); a repeated key keeps its last value.
inline std::map<std::string, std::string> section_keys(const std::string& path,
                                                       const std::string& wanted) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::map<std::string, std::string> keys;
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == ';') continue;
    if (line[0] == '[') {
      section = line;
      continue;
    }
    const std::size_t eq = line.find('=');
    if (section == wanted && eq != std::string::npos) {
      keys[line.substr(0, eq)] = line.substr(eq + 1);
    }
  }
  return keys;
}

inline std::map<std::string, std::string> service_keys(const std::string& path) {
  return section_keys(path, "[Service]");
}

inline std::vector<std::string> exec_start_argv(const std::string& path) {
  const auto keys = service_keys(path);
  const auto it = keys.find("ExecStart");
  if (it == keys.end()) throw std::runtime_error(path + ": no ExecStart");
  if (it->second.find_first_of("\"'%$\\") != std::string::npos) {
    throw std::runtime_error(path + ": ExecStart uses quoting or specifiers this test cannot run");
  }
  std::istringstream words(it->second);
  std::vector<std::string> argv;
  for (std::string w; words >> w;) argv.push_back(w);
  return argv;
}

// "2s", "500ms", "3" (seconds) -> microseconds, as systemd.time(7) reads these simple spans.
inline long long span_usec(const std::string& text) {
  std::size_t used = 0;
  const long long n = std::stoll(text, &used);
  const std::string unit = text.substr(used);
  if (unit.empty() || unit == "s") return n * 1'000'000;
  if (unit == "ms") return n * 1'000;
  throw std::runtime_error("time span '" + text + "': unit not understood here");
}

}  // namespace fsae::deploy::test
