// Bad bytes of any kind: every prefix and single-byte change of valid map files either parses
// or fails with a located message; none crashes (ASan/UBSan builds run this too).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "control/map/geojson.hpp"
#include "control/map/wyp_format.hpp"
#include "tests/control/map_test_util.hpp"

namespace fsae::control::map {
namespace {

constexpr char kReplacements[] = {'\0', ',', '#', '\n', '-', '9', 'e', 'F', 'V', '.', '\xff'};

// `stride` > 1 changes every stride-th byte only, to keep the sanitizer builds fast.
template <class Parse>
void sweep(const std::string& valid, const std::string& prefix, Parse parse,
           std::size_t stride = 1) {
  auto m = std::make_unique<Map>();
  for (std::size_t n = 0; n <= valid.size(); ++n) {
    const Status s = parse(valid.substr(0, n), *m);
    if (!s.ok()) {
      ASSERT_EQ(s.error.rfind(prefix, 0), 0U) << s.error;
    }
  }
  for (std::size_t i = 0; i < valid.size(); i += stride) {
    for (char r : kReplacements) {
      std::string bad = valid;
      bad[i] = r;
      const Status s = parse(bad, *m);
      if (s.ok()) {
        ASSERT_TRUE(m->has_datum);
      } else {
        ASSERT_EQ(s.error.rfind(prefix, 0), 0U) << s.error;
      }
    }
  }
}

TEST(ControlMapMutation, WypPrefixesAndByteChanges) {
  auto m = test::line_map(4);
  m->closed = true;
  std::string text;
  ASSERT_TRUE(format_wyp(*m, WypVersion::v2, text).ok());
  sweep(text, "m.wyp", [](const std::string& t, Map& out) { return parse_wyp(t, "m.wyp", out); });
  m->closed = false;
  for (auto& w : m->waypoints) w.speed_limit_mps = 0.0;
  ASSERT_TRUE(format_wyp(*m, WypVersion::v1_legacy, text).ok());
  sweep(text, "m.wyp", [](const std::string& t, Map& out) { return parse_wyp(t, "m.wyp", out); });
}

TEST(ControlMapMutation, GeoJsonPrefixesAndByteChanges) {
  auto m = test::line_map(2);
  std::string text;
  ASSERT_TRUE(format_geojson(*m, text).ok());
  sweep(
      text, "m.json",
      [](const std::string& t, Map& out) { return parse_geojson(t, "m.json", out); }, 3);
}

}  // namespace
}  // namespace fsae::control::map
