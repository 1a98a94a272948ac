#include "estimation/heading/weight_table.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace fsae::estimation {
namespace {

double parse_number(const std::string& s, const std::string& key, const std::string& knot) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  while (end != nullptr && (*end == ' ' || *end == '\t')) ++end;
  if (s.empty() || end == s.c_str() || *end != '\0' || !std::isfinite(v)) {
    throw std::invalid_argument(key + ": knot \"" + knot + "\" is not speed_mps:weight");
  }
  return v;
}

}  // namespace

WeightTable WeightTable::parse(const std::string& text, const std::string& key) {
  WeightTable t;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string knot = text.substr(start, comma - start);
    start = comma + 1;
    if (knot.find_first_not_of(" \t") == std::string::npos) {
      if (comma == text.size()) break;
      throw std::invalid_argument(key + ": empty knot in \"" + text + "\"");
    }
    const std::size_t colon = knot.find(':');
    if (colon == std::string::npos) {
      throw std::invalid_argument(key + ": knot \"" + knot + "\" is not speed_mps:weight");
    }
    const double speed = parse_number(knot.substr(0, colon), key, knot);
    const double weight = parse_number(knot.substr(colon + 1), key, knot);
    if (speed < 0) throw std::invalid_argument(key + ": knot \"" + knot + "\": negative speed");
    if (weight < 0 || weight > 1) {
      throw std::invalid_argument(key + ": knot \"" + knot + "\": weight outside 0..1");
    }
    if (t.n_ > 0 && speed <= t.speed_mps_[t.n_ - 1]) {
      throw std::invalid_argument(key + ": knot \"" + knot +
                                  "\": speeds must increase from knot to knot");
    }
    if (t.n_ == kMaxKnots) {
      throw std::invalid_argument(key + ": more than " + std::to_string(kMaxKnots) + " knots");
    }
    t.speed_mps_[t.n_] = speed;
    t.weight_[t.n_] = weight;
    ++t.n_;
  }
  if (t.n_ == 0) throw std::invalid_argument(key + ": no knots");
  return t;
}

double WeightTable::at(double speed_mps) const noexcept {
  if (speed_mps <= speed_mps_[0]) return weight_[0];
  for (std::size_t i = 1; i < n_; ++i) {
    if (speed_mps <= speed_mps_[i]) {
      const double f = (speed_mps - speed_mps_[i - 1]) / (speed_mps_[i] - speed_mps_[i - 1]);
      return weight_[i - 1] + f * (weight_[i] - weight_[i - 1]);
    }
  }
  return weight_[n_ - 1];
}

}  // namespace fsae::estimation
