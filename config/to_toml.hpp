#pragma once
// The values of one section as TOML that a Loader bound to the same section loads back: a
// device's set-up in a capture header, say.

#include <sstream>
#include <string>

#include "config/params.hpp"

namespace fsae::config {

template <class Cfg>
std::string to_toml(const Section<Cfg>& section, const Cfg& values) {
  Cfg copy = values;
  Loader loader;
  loader.bind(section, copy);  // writes the defaults into copy...
  copy = values;               // ...which the values then replace; printing reads copy
  std::ostringstream out;
  loader.print(out);
  return out.str();
}

}  // namespace fsae::config
