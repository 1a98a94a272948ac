#include "tests/mission/truth_tail.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "rt/clock.hpp"

namespace fsae::mission {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

TruthTail::~TruthTail() {
  if (file_ != nullptr) std::fclose(file_);
}

bool TruthTail::open(const std::filesystem::path& path) {
  path_ = path;
  file_ = std::fopen(path.c_str(), "r");
  return file_ != nullptr;
}

void TruthTail::poll(std::vector<TruthSample>& out) {
  if (file_ == nullptr) return;
  char buf[8192];
  std::size_t n = 0;
  std::clearerr(file_);
  while ((n = std::fread(buf, 1, sizeof buf, file_)) > 0) partial_.append(buf, n);
  const std::int64_t now = rt::monotonic_now_ns();
  std::size_t start = 0;
  for (std::size_t nl; (nl = partial_.find('\n', start)) != std::string::npos; start = nl + 1) {
    const std::string line = partial_.substr(start, nl - start);
    ++line_;
    const auto cells = split_csv(line);
    const auto fail = [&](const std::string& why) {
      throw std::runtime_error(path_.string() + ":" + std::to_string(line_) + ": " + why);
    };
    if (line_ == 1) {
      columns_ = cells.size();
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const std::string& c = cells[i];
        const int at = static_cast<int>(i);
        if (c == "time_s") col_time_ = at;
        if (c == "east_m") col_e_ = at;
        if (c == "north_m") col_n_ = at;
        if (c == "vx_mps") col_vx_ = at;
        if (c == "vy_mps") col_vy_ = at;
        if (c == "drive_power") col_power_ = at;
        if (c == "brake_applied" || c == "brake_interlock") col_brake_ = at;
      }
      for (const auto& [col, name] : {std::pair{col_time_, "time_s"},
                                      {col_e_, "east_m"},
                                      {col_n_, "north_m"},
                                      {col_vx_, "vx_mps"},
                                      {col_vy_, "vy_mps"},
                                      {col_power_, "drive_power"},
                                      {col_brake_, "brake_applied (or brake_interlock)"}}) {
        if (col < 0) fail(std::string("no column '") + name + "' in the header");
      }
      continue;
    }
    if (cells.size() != columns_) {
      fail("expected " + std::to_string(columns_) + " columns, got " +
           std::to_string(cells.size()) + " in '" + line + "'");
    }
    const auto num = [&](int col) {
      const std::string& c = cells[static_cast<std::size_t>(col)];
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || end != c.c_str() + c.size() || !std::isfinite(v)) {
        fail("column " + std::to_string(col + 1) + " is not a number: '" + c + "'");
      }
      return v;
    };
    TruthSample t;
    t.time_s = num(col_time_);
    t.east_m = num(col_e_);
    t.north_m = num(col_n_);
    t.speed_mps = std::hypot(num(col_vx_), num(col_vy_));
    t.drive_power = num(col_power_) != 0;
    t.brake_applied = num(col_brake_) != 0;
    t.seen_ns = now;
    out.push_back(t);
  }
  partial_.erase(0, start);
}

}  // namespace fsae::mission
