#include "rt/readiness/readiness_params.hpp"

namespace fsae::rt {

const config::Section<ReadinessParams>& readiness_section() {
  using P = ReadinessParams;
  static const config::Section<P> section{
      "rtcheck",
      {
          // Not "/" only in tests: a fixture tree of proc/ and sys/ stands for another PC.
          config::text("root", &P::root, "/", {},
                       "Directory whose proc/ and sys/ the RT readiness check reads"),
      }};
  return section;
}

}  // namespace fsae::rt
