// The GPS emulator's output, decoded by our own NMEA parser, against the truth it was given
// and the statistics it was configured with (seeded, many samples, loose bounds).
#include "sim/devices/gps_emulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/nmea/pmtk.hpp"

namespace fsae::sim {
namespace {

namespace nmea = drivers::nmea;

constexpr double kUwaLat = -31.980569;  // the original car's datum (research notes §0.2)
constexpr double kUwaLon = 115.817807;
constexpr std::int64_t kUtc2026 = 1'780'000'000'000'000'000;  // 2026-05-28 20:26:40 UTC
constexpr std::int64_t kSecond = 1'000'000'000;

struct Decoded {
  std::vector<nmea::Gga> gga;
  std::vector<nmea::Rmc> rmc;
  std::vector<nmea::Vtg> vtg;
  std::vector<nmea::Gsa> gsa;
  std::vector<nmea::Gsv> gsv;
  std::vector<nmea::PmtkAck> acks;
  int errors = 0;
};

struct Rig {
  explicit Rig(const GpsProfile& profile, std::uint64_t seed = 1)
      : datum(kUwaLat, kUwaLon, 20.0), gps(profile, datum, seed, kUtc2026), truth(1000) {}

  // Runs at 100 Hz truth steps with a constant velocity from (e0, n0), decoding everything.
  void run(double seconds, double ve = 0, double vn = 0) {
    const auto steps = static_cast<int>(std::lround(seconds * 1e9 / static_cast<double>(step_ns)));
    for (int i = 0; i < steps; ++i) {
      if (!truth.empty()) now_ns += step_ns;
      Truth t;
      t.time_ns = now_ns;
      t.east_m = e0 + ve * static_cast<double>(now_ns) * 1e-9;
      t.north_m = n0 + vn * static_cast<double>(now_ns) * 1e-9;
      t.ve_mps = ve;
      t.vn_mps = vn;
      truth.push(t);
      std::string out;
      gps.poll(now_ns, truth, out);
      feed(out);
    }
  }
  void feed(const std::string& bytes) {
    parser.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                [&](const auto& m) {
                  using T = std::decay_t<decltype(m)>;
                  if constexpr (std::is_same_v<T, nmea::Gga>) d.gga.push_back(m);
                  if constexpr (std::is_same_v<T, nmea::Rmc>) d.rmc.push_back(m);
                  if constexpr (std::is_same_v<T, nmea::Vtg>) d.vtg.push_back(m);
                  if constexpr (std::is_same_v<T, nmea::Gsa>) d.gsa.push_back(m);
                  if constexpr (std::is_same_v<T, nmea::Gsv>) d.gsv.push_back(m);
                  if constexpr (std::is_same_v<T, nmea::PmtkAck>) d.acks.push_back(m);
                  if constexpr (std::is_same_v<T, nmea::ParseError>) ++d.errors;
                });
  }
  void send(std::string_view command) {
    gps.receive(std::span(reinterpret_cast<const std::uint8_t*>(command.data()), command.size()));
  }
  void enu(const nmea::Gga& g, double& e, double& n) const {
    double u = 0;
    datum.to_enu({g.lat_deg, g.lon_deg, g.alt_msl_m}, e, n, u);
  }

  Datum datum;
  GpsEmulator gps;
  TruthHistory truth;
  nmea::Parser parser;
  Decoded d;
  std::int64_t now_ns = 0;
  std::int64_t step_ns = 10'000'000;  // truth and poll step
  double e0 = 0, n0 = 0;
};

GpsProfile consumer() {
  return gps_profile_section().defaults();
}

TEST(GpsEmulator, FiveHertzByDefaultAllSentencesDecode) {
  Rig rig(consumer());
  rig.run(10.0);
  EXPECT_EQ(rig.d.errors, 0);
  // Epochs 0, 0.2, ... leave 0.1 s later: by t = 10 s, epochs 0..9.8 are out (50 fixes).
  EXPECT_EQ(rig.d.gga.size(), 50u);
  EXPECT_EQ(rig.d.rmc.size(), 50u);
  EXPECT_EQ(rig.d.vtg.size(), 50u);
  EXPECT_EQ(rig.d.gsa.size(), 50u);
  EXPECT_EQ(rig.d.gsv.size(), 10u * 3u);  // every 5th fix, 12 in view = 3 sentences
  EXPECT_EQ(rig.d.gga[0].fix_quality, 1);
  EXPECT_EQ(rig.d.gga[0].num_sats, 8);
  EXPECT_TRUE(rig.d.rmc[0].valid);
  EXPECT_EQ(rig.d.rmc[0].date.year, 2026);
  EXPECT_EQ(rig.d.rmc[0].date.month, 5);
  EXPECT_EQ(rig.d.rmc[0].date.day, 28);
  // Time of day of epoch k is 20:26:40 + 0.2 k.
  EXPECT_EQ(rig.d.rmc[3].time_of_day_ns, (20 * 3600 + 26 * 60 + 40) * kSecond + 600'000'000);
  EXPECT_EQ(rig.d.gsa[0].fix_type, 3);
  EXPECT_EQ(rig.d.gsa[0].num_prns, 8);
}

TEST(GpsEmulator, Pmtk220SetsOneFiveOrTenHertzAndIsAcknowledged) {
  for (const int ms : {100, 200, 1000}) {
    Rig rig(consumer());
    rig.send(nmea::pmtk220_update_interval(ms)->view());
    rig.run(0.01);
    ASSERT_EQ(rig.d.acks.size(), 1u);
    EXPECT_EQ(rig.d.acks[0].command, 220);
    EXPECT_EQ(rig.d.acks[0].flag, nmea::AckFlag::success);
    const std::size_t before = rig.d.rmc.size();
    rig.run(10.0);
    EXPECT_NEAR(static_cast<double>(rig.d.rmc.size() - before), 10000.0 / ms, 1.0) << ms;
    EXPECT_EQ(rig.gps.interval_ms(), ms);
  }
}

TEST(GpsEmulator, RefusesOtherRatesAndUnknownCommandsIgnoresBadChecksums) {
  Rig rig(consumer());
  rig.send(nmea::pmtk220_update_interval(500)->view());  // valid range, unsupported rate
  rig.send("$PMTK220,abc*00\r\n");                       // bad checksum: silently dropped
  rig.send(nmea::pmtk_sentence("PMTK220,50").view());    // below the MTK minimum
  rig.send(nmea::pmtk_sentence("PMTK999,1").view());     // unknown command
  rig.run(0.01);
  ASSERT_EQ(rig.d.acks.size(), 3u);
  EXPECT_EQ(rig.d.acks[0].flag, nmea::AckFlag::failed);
  EXPECT_EQ(rig.d.acks[1].flag, nmea::AckFlag::invalid);
  EXPECT_EQ(rig.d.acks[2].command, 999);
  EXPECT_EQ(rig.d.acks[2].flag, nmea::AckFlag::unsupported);
  EXPECT_EQ(rig.gps.counters().bad_lines, 1u);
  EXPECT_EQ(rig.gps.interval_ms(), 200);
}

TEST(GpsEmulator, Pmtk314TurnsSentencesOff) {
  Rig rig(consumer());
  nmea::SentenceRates rates;
  rates.rmc = 1;
  rates.gga = 1;
  rig.send(nmea::pmtk314_sentence_output(rates)->view());
  rig.run(2.0);
  EXPECT_EQ(rig.d.acks.at(0).flag, nmea::AckFlag::success);
  EXPECT_EQ(rig.d.vtg.size(), 0u);
  EXPECT_EQ(rig.d.gsv.size(), 0u);
  EXPECT_EQ(rig.d.rmc.size(), rig.d.gga.size());
}

// The paper's figure: 1.5 m mean deviation from the mean position over a 40 minute test.
TEST(GpsEmulator, StationaryMeanDeviationOverFortyMinutesMatchesThePaper) {
  std::vector<double> per_run;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Rig rig(consumer(), seed);
    rig.step_ns = 100'000'000;     // stationary: a coarse poll loses nothing
    nmea::SentenceRates gga_only;  // the noise draws do not depend on the sentences sent
    gga_only.gga = 1;
    rig.send(nmea::pmtk314_sentence_output(gga_only)->view());
    rig.run(40 * 60.0);
    ASSERT_EQ(rig.d.errors, 0);
    double me = 0, mn = 0;
    std::vector<std::pair<double, double>> pts;
    for (const auto& g : rig.d.gga) {
      double e = 0, n = 0;
      rig.enu(g, e, n);
      pts.emplace_back(e, n);
      me += e;
      mn += n;
    }
    me /= static_cast<double>(pts.size());
    mn /= static_cast<double>(pts.size());
    double dev = 0;
    for (const auto& [e, n] : pts) dev += std::hypot(e - me, n - mn);
    per_run.push_back(dev / static_cast<double>(pts.size()));
  }
  const double mean =
      std::accumulate(per_run.begin(), per_run.end(), 0.0) / static_cast<double>(per_run.size());
  std::printf("mean deviation from the mean over 40 min: %.2f m (6 seeds)\n", mean);
  EXPECT_NEAR(mean, 1.5, 0.3);
}

TEST(GpsEmulator, WhiteNoiseAndBiasMatchConfiguredSigmas) {
  auto p = consumer();
  p.bias_sigma_m = 0;  // white noise alone: the per-axis sample sigma is the configured one
  p.white_sigma_m = 2.0;
  p.minute_decimals = 6;
  Rig rig(p);
  rig.run(600.0);
  double s2 = 0;
  for (const auto& g : rig.d.gga) {
    double e = 0, n = 0;
    rig.enu(g, e, n);
    s2 += e * e + n * n;
  }
  const double sigma = std::sqrt(s2 / (2.0 * static_cast<double>(rig.d.gga.size())));
  EXPECT_NEAR(sigma, 2.0, 0.1);
}

TEST(GpsEmulator, DecodedPositionTracksTruthWithinNoise) {
  Rig rig(rtk_gps_profile());
  rig.e0 = 120.0;
  rig.n0 = -40.0;
  rig.run(20.0, 0.0, -8.0);  // driving south at 8 m/s
  ASSERT_FALSE(rig.d.gga.empty());
  EXPECT_EQ(rig.d.gga[0].fix_quality, 4);
  for (std::size_t i = 0; i < rig.d.gga.size(); ++i) {
    double e = 0, n = 0;
    rig.enu(rig.d.gga[i], e, n);
    const double t = 0.2 * static_cast<double>(i);  // the fix epoch, not the emission time
    EXPECT_NEAR(e, 120.0, 0.06);
    EXPECT_NEAR(n, -40.0 - 8.0 * t, 0.06);
  }
  EXPECT_NEAR(rig.d.rmc.back().track_deg, 180.0, 1.0);
  EXPECT_NEAR(rig.d.rmc.back().speed_mps, 8.0, 0.1);
}

double course_sigma_deg(double speed_mps) {
  Rig rig(consumer());
  rig.run(300.0, speed_mps, 0.0);  // east: course 90
  double s2 = 0;
  int n = 0;
  for (const auto& r : rig.d.rmc) {
    if (!r.has_track) continue;
    const double err = std::remainder(r.track_deg - 90.0, 360.0);
    s2 += err * err;
    ++n;
  }
  return n > 0 ? std::sqrt(s2 / n) : 0.0;
}

TEST(GpsEmulator, CourseNoiseGrowsAsSpeedFalls) {
  const double at_1 = course_sigma_deg(1.0);
  const double at_3 = course_sigma_deg(3.0);
  const double at_10 = course_sigma_deg(10.0);
  std::printf("course sigma: %.2f deg at 1 m/s, %.2f at 3, %.2f at 10\n", at_1, at_3, at_10);
  // 0.1 m/s per axis: about atan(0.1 / v).
  EXPECT_NEAR(at_1, 5.7, 1.0);
  EXPECT_NEAR(at_10, 0.57, 0.1);
  EXPECT_GT(at_1, at_3);
  EXPECT_GT(at_3, at_10);
}

TEST(GpsEmulator, NoCourseAtStandstill) {
  Rig rig(consumer());
  rig.run(60.0);
  int with_course = 0;
  for (const auto& r : rig.d.rmc) with_course += r.has_track ? 1 : 0;
  for (const auto& v : rig.d.vtg) with_course += v.has_track ? 1 : 0;
  // 0.1 m/s per axis exceeds the 0.4 m/s threshold with p = exp(-8): ~0.1 of 600 sentences.
  EXPECT_LE(with_course, 2);
}

TEST(GpsEmulator, OutageSendsNoFixAndGlitchJumps) {
  Rig rig(consumer());
  rig.gps.set_outage(2 * kSecond, 4 * kSecond);
  rig.gps.set_glitch(6 * kSecond, 7 * kSecond, 30.0, 0.0);
  rig.run(8.0);
  EXPECT_EQ(rig.d.errors, 0);
  int invalid = 0, jumped = 0;
  for (std::size_t i = 0; i < rig.d.gga.size(); ++i) {
    const auto& g = rig.d.gga[i];
    if (!g.has_position) {
      ++invalid;
      EXPECT_EQ(g.fix_quality, 0);
      EXPECT_FALSE(rig.d.rmc[i].valid);
      continue;
    }
    double e = 0, n = 0;
    rig.enu(g, e, n);
    if (e > 20) ++jumped;
  }
  EXPECT_EQ(invalid, 10);  // epochs 2.0 .. 3.8
  EXPECT_EQ(jumped, 5);    // epochs 6.0 .. 6.8
}

TEST(GpsEmulator, LatencyDelaysOutputPastTheEpoch) {
  auto p = consumer();
  p.latency_s = 0.15;
  Rig rig(p);
  rig.run(0.14);
  EXPECT_TRUE(rig.d.gga.empty());
  rig.run(0.02);
  ASSERT_EQ(rig.d.gga.size(), 1u);
  EXPECT_EQ(rig.d.gga[0].time_of_day_ns, (20 * 3600 + 26 * 60 + 40) * kSecond);
}

}  // namespace
}  // namespace fsae::sim
