// Field decoding of each sentence type, with the pitfalls of protocols.md §3.8. Expected values
// are worked out by hand in the comments (decimal degrees = dd + mm.mmmm / 60).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/drivers/nmea/nmea_test_util.hpp"

namespace fsae::drivers::nmea::test {
namespace {

constexpr double kMpsPerKnot = 1852.0 / 3600.0;
constexpr std::int64_t kSecond = 1'000'000'000;

TEST(NmeaTestHelper, ChecksumMatchesTheCaptureAndProtocolNotes) {
  // Checksums printed in the QStarz capture and in protocols.md §3.5.
  EXPECT_EQ(
      sentence("GPGGA,145243.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000"),
      "$GPGGA,145243.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000*5F\r\n");
  EXPECT_EQ(sentence("GPGSV,1,1,00"), "$GPGSV,1,1,00*79\r\n");
}

TEST(NmeaGga, MtkFixFromTheCapture) {
  const auto m = only<Gga>(
      sentence("GPGGA,145243.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000"));
  EXPECT_EQ(m.talker.view(), "GP");
  ASSERT_TRUE(m.has_time);
  EXPECT_EQ(m.time_of_day_ns, (14 * 3600 + 52 * 60 + 43) * kSecond);
  ASSERT_TRUE(m.has_position);
  EXPECT_NEAR(m.lat_deg, 34.03294, 1e-12);          // 34 + 1.9764/60
  EXPECT_NEAR(m.lon_deg, -117.74712333333, 1e-10);  // -(117 + 44.8274/60)
  EXPECT_EQ(m.fix_quality, 2);
  EXPECT_EQ(m.num_sats, 10);
  EXPECT_DOUBLE_EQ(m.hdop, 0.87);
  ASSERT_TRUE(m.has_alt);
  EXPECT_DOUBLE_EQ(m.alt_msl_m, 234.7);
  ASSERT_TRUE(m.has_geoid_sep);
  EXPECT_DOUBLE_EQ(m.geoid_sep_m, -33.2);
  EXPECT_DOUBLE_EQ(m.dgps_age_s, 0.0);
  EXPECT_EQ(m.dgps_station, 0);
}

TEST(NmeaGga, AnyTalkerAndVariableDecimals) {
  const auto m =
      only<Gga>(sentence("GNGGA,092750.5,5321.68,N,00630.3372,E,1,8,1.03,61.7,M,55.2,M,,"));
  EXPECT_EQ(m.talker.view(), "GN");
  EXPECT_EQ(m.time_of_day_ns, (9 * 3600 + 27 * 60 + 50) * kSecond + 500'000'000);
  EXPECT_NEAR(m.lat_deg, 53.0 + 21.68 / 60.0, 1e-12);  // 53.361333...
  EXPECT_NEAR(m.lon_deg, 6.50562, 1e-12);              // 6 + 30.3372/60
  EXPECT_EQ(m.num_sats, 8);
  EXPECT_TRUE(std::isnan(m.dgps_age_s));
  EXPECT_EQ(m.dgps_station, -1);
}

TEST(NmeaGga, EmptyFieldsBeforeAFix) {
  const auto m = only<Gga>(sentence("GPGGA,,,,,,,,,,,,,,"));
  EXPECT_FALSE(m.has_time);
  EXPECT_FALSE(m.has_position);
  EXPECT_EQ(m.fix_quality, 0);
  EXPECT_EQ(m.num_sats, 0);
  EXPECT_TRUE(std::isnan(m.hdop));
  EXPECT_FALSE(m.has_alt);
}

TEST(NmeaGga, ZerosInsteadOfBlanksDecodeAsZerosWithQualityZero) {
  // Some MTK firmware sends zeros before a fix; fix_quality 0 is what says "invalid".
  const auto m =
      only<Gga>(sentence("GPGGA,235947.000,0000.0000,N,00000.0000,E,0,0,,0.0,M,0.0,M,,0000"));
  EXPECT_TRUE(m.has_position);
  EXPECT_EQ(m.lat_deg, 0.0);
  EXPECT_EQ(m.fix_quality, 0);
  EXPECT_EQ(m.num_sats, 0);
}

TEST(NmeaRmc, MtkFixFromTheCapture) {
  const auto m =
      only<Rmc>(sentence("GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.00,119.27,030610,,,D"));
  EXPECT_TRUE(m.valid);
  ASSERT_TRUE(m.has_date);
  EXPECT_EQ(m.date.year, 2010);
  EXPECT_EQ(m.date.month, 6);
  EXPECT_EQ(m.date.day, 3);
  EXPECT_TRUE(m.has_speed);
  EXPECT_EQ(m.speed_mps, 0.0);
  ASSERT_TRUE(m.has_track);
  EXPECT_DOUBLE_EQ(m.track_deg, 119.27);
  EXPECT_FALSE(m.has_mag_var);
  EXPECT_EQ(m.faa_mode, 'D');
}

TEST(NmeaRmc, PreNmea23FormWithoutFaaModeAndMagneticVariation) {
  const auto m =
      only<Rmc>(sentence("GPRMC,225446,A,4916.45,N,12311.12,W,000.5,054.7,191194,020.3,E"));
  EXPECT_EQ(m.time_of_day_ns, (22 * 3600 + 54 * 60 + 46) * kSecond);
  EXPECT_NEAR(m.lat_deg, 49.274166666667, 1e-10);    // 49 + 16.45/60
  EXPECT_NEAR(m.lon_deg, -123.185333333333, 1e-10);  // -(123 + 11.12/60)
  EXPECT_NEAR(m.speed_mps, 0.5 * 0.514444444, 1e-8);
  EXPECT_DOUBLE_EQ(m.track_deg, 54.7);
  EXPECT_EQ(m.date.year, 1994);
  EXPECT_EQ(m.date.month, 11);
  EXPECT_EQ(m.date.day, 19);
  EXPECT_DOUBLE_EQ(m.mag_var_deg, 20.3);
  EXPECT_EQ(m.faa_mode, '\0');
}

TEST(NmeaRmc, Nmea41NavStatusAndEmptyCourse) {
  const auto m =
      only<Rmc>(sentence("GNRMC,001031.00,A,4404.13993,N,12118.86023,W,0.146,,100117,,,A,V"));
  EXPECT_FALSE(m.has_track);  // empty when stationary
  EXPECT_NEAR(m.speed_mps, 0.146 * kMpsPerKnot, 1e-12);
  EXPECT_EQ(m.date.year, 2017);
  EXPECT_EQ(m.nav_status, 'V');
  EXPECT_NEAR(m.lat_deg, 44.0 + 4.13993 / 60.0, 1e-12);
}

TEST(NmeaRmc, FaaModeNotValidOverridesStatusA) {
  EXPECT_FALSE(
      only<Rmc>(sentence("GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.00,119.27,030610,,,N"))
          .valid);
}

TEST(NmeaRmc, AllEmptyBeforeAFix) {
  const auto m = only<Rmc>(sentence("GPRMC,,V,,,,,,,,,,N"));
  EXPECT_FALSE(m.valid);
  EXPECT_FALSE(m.has_time);
  EXPECT_FALSE(m.has_date);
  EXPECT_FALSE(m.has_position);
  EXPECT_FALSE(m.has_speed);
  EXPECT_EQ(m.faa_mode, 'N');
}

TEST(NmeaRmc, SouthernHemisphereFromTheNotes) {
  // protocols.md §3.1: 3158.8632,S = -31.981053 deg.
  const auto m =
      only<Rmc>(sentence("GPRMC,120000.200,A,3158.8632,S,11549.0684,E,12.5,90.0,290224,,,A"));
  EXPECT_NEAR(m.lat_deg, -31.98105333, 1e-8);
  EXPECT_NEAR(m.lon_deg, 115.81780667, 1e-8);                      // 115 + 49.0684/60
  EXPECT_EQ(m.time_of_day_ns, 12 * 3600 * kSecond + 200'000'000);  // .200 steps at 5 Hz
  EXPECT_EQ(m.date.day, 29);                                       // 2024 is a leap year
}

TEST(NmeaVtg, NewFormWithFaaMode) {
  const auto m = only<Vtg>(sentence("GPVTG,119.27,T,,M,10.00,N,18.52,K,D"));
  EXPECT_FALSE(m.old_form);
  EXPECT_DOUBLE_EQ(m.track_deg, 119.27);
  EXPECT_FALSE(m.has_track_mag);
  EXPECT_NEAR(m.speed_mps, 10 * kMpsPerKnot, 1e-12);  // 5.144 m/s
  EXPECT_EQ(m.faa_mode, 'D');
}

TEST(NmeaVtg, OldFormWithoutUnitLetters) {
  const auto m = only<Vtg>(sentence("GPVTG,054.7,034.4,005.5,010.2"));
  EXPECT_TRUE(m.old_form);
  EXPECT_DOUBLE_EQ(m.track_deg, 54.7);
  EXPECT_DOUBLE_EQ(m.track_mag_deg, 34.4);
  EXPECT_NEAR(m.speed_mps, 5.5 * kMpsPerKnot, 1e-12);
}

TEST(NmeaVtg, KmhOnlyAndEmptyCourse) {
  const auto m = only<Vtg>(sentence("GPVTG,,T,,M,,N,36.0,K,A"));
  EXPECT_FALSE(m.has_track);
  EXPECT_NEAR(m.speed_mps, 10.0, 1e-12);  // 36 km/h
}

TEST(NmeaGsa, MtkFromTheCapture) {
  const auto m = only<Gsa>(sentence("GPGSA,A,3,14,09,22,18,19,24,06,21,03,31,,,1.58,0.87,1.31"));
  EXPECT_EQ(m.mode, 'A');
  EXPECT_EQ(m.fix_type, 3);
  ASSERT_EQ(m.num_prns, 10);
  EXPECT_EQ(m.prns[0], 14);
  EXPECT_EQ(m.prns[9], 31);
  EXPECT_DOUBLE_EQ(m.pdop, 1.58);
  EXPECT_DOUBLE_EQ(m.hdop, 0.87);
  EXPECT_DOUBLE_EQ(m.vdop, 1.31);
}

TEST(NmeaGsa, NoFixAndNmea411SystemId) {
  const auto none = only<Gsa>(sentence("GPGSA,A,1,,,,,,,,,,,,,,,"));
  EXPECT_EQ(none.fix_type, 1);
  EXPECT_EQ(none.num_prns, 0);
  EXPECT_TRUE(std::isnan(none.pdop));
  const auto gn = only<Gsa>(sentence("GNGSA,A,3,80,71,73,79,69,,,,,,,,1.83,1.09,1.47,2"));
  EXPECT_EQ(gn.num_prns, 5);
  EXPECT_EQ(gn.system_id, 2);
}

TEST(NmeaGsv, FullBlockFromTheCapture) {
  const auto m =
      only<Gsv>(sentence("GPGSV,3,1,11,14,86,335,41,22,54,049,36,24,54,134,38,51,48,161,31"));
  EXPECT_EQ(m.total_sentences, 3);
  EXPECT_EQ(m.sentence_number, 1);
  EXPECT_EQ(m.sats_in_view, 11);
  ASSERT_EQ(m.num_satellites, 4);
  EXPECT_EQ(m.satellites[0].prn, 14);
  EXPECT_EQ(m.satellites[0].elevation_deg, 86.0F);
  EXPECT_EQ(m.satellites[0].azimuth_deg, 335.0F);
  EXPECT_EQ(m.satellites[3].snr_db, 31.0F);
}

TEST(NmeaGsv, PartialLastBlockMissingSnrAndFloatSnr) {
  const auto last = only<Gsv>(sentence("GPGSV,3,3,11,31,19,169,29,21,16,136,,09,11,039,34.5"));
  ASSERT_EQ(last.num_satellites, 3);
  EXPECT_TRUE(std::isnan(last.satellites[1].snr_db));  // untracked
  EXPECT_EQ(last.satellites[2].snr_db, 34.5F);         // float SNR (minmea PR #91)
  // Last block without even the SNR's comma.
  const auto cut = only<Gsv>(sentence("GPGSV,1,1,01,05,40,083"));
  ASSERT_EQ(cut.num_satellites, 1);
  EXPECT_TRUE(std::isnan(cut.satellites[0].snr_db));
}

TEST(NmeaGsv, ZeroSatellitesMoreThanTwelveAndSignalId) {
  const auto zero = only<Gsv>("$GPGSV,1,1,00*79\r\n");
  EXPECT_EQ(zero.sats_in_view, 0);
  EXPECT_EQ(zero.num_satellites, 0);
  // 16 in view: sentence 4 of 4 holds satellites 13..16.
  const auto fourth =
      only<Gsv>(sentence("GLGSV,4,4,16,85,10,300,20,86,20,310,,87,30,320,25,88,40,330,30"));
  EXPECT_EQ(fourth.talker.view(), "GL");
  EXPECT_EQ(fourth.num_satellites, 4);
  const auto sig = only<Gsv>(sentence("GPGSV,1,1,01,05,40,083,46,1"));
  EXPECT_EQ(sig.num_satellites, 1);
  EXPECT_EQ(sig.signal_id, 1);
}

TEST(NmeaGst, SigmasInMetres) {
  const auto m = only<Gst>(sentence("GPGST,024603.00,3.2,6.6,4.7,47.3,5.8,5.6,22.0"));
  EXPECT_EQ(m.time_of_day_ns, (2 * 3600 + 46 * 60 + 3) * kSecond);
  EXPECT_DOUBLE_EQ(m.rms_m, 3.2);
  EXPECT_DOUBLE_EQ(m.sigma_major_m, 6.6);
  EXPECT_DOUBLE_EQ(m.orientation_deg, 47.3);
  EXPECT_DOUBLE_EQ(m.sigma_lat_m, 5.8);
  EXPECT_DOUBLE_EQ(m.sigma_lon_m, 5.6);
  EXPECT_DOUBLE_EQ(m.sigma_alt_m, 22.0);
}

// Truncated or corrupted sentences whose checksum is right (computed on the damaged text) must
// fail the field checks.
TEST(NmeaMalformed, SyntaxAndRangeChecksCatchWhatTheXorMisses) {
  const char* bodies[] = {
      "GPGGA,14524,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000",  // time cut
      "GPGGA,145243.000,340,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000",   // lat cut
      "GPGGA,145243.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000",  // field lost
      "GPGGA,145243.000,3460.0000,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,,",     // 60 minutes
      "GPGGA,145243.000,3401.9764,X,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,,",     // hemisphere
      "GPGGA,145243.000,3401.9764,N,,W,2,10,0.87,234.7,M,-33.2,M,,",               // half position
      "GPGGA,145243.000,3401.9764,N,11744.8274,W,9,10,0.87,234.7,M,-33.2,M,,",     // quality 9
      "GPGGA,246000.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,,",     // hour 24
      "GPGGA,145243.000,3401.9764,N,18100.0000,W,2,10,0.87,234.7,M,-33.2,M,,",     // lon > 180
      "GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.00,119.27,310210,,,D",        // 31 Feb
      "GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.00,119.27",                   // cut short
      "GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.00,119.27,0306,,,D",          // date cut
      "GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.0.0,119.27,030610,,,D",       // two points
      "GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.,119.27,030610,,,D",          // "0."
      "GPRMC,145243.000,Q,3401.9764,N,11744.8274,W,0.00,119.27,030610,,,D",        // status
      "GPVTG,119.27,T,,M,0.00,X,0.00,K,D",                                         // unit
      "GPVTG,119.27,T,,M,0.00",                                                    // cut
      "GPGSA,A,4,14,09,22,18,19,24,06,21,03,31,,,1.58,0.87,1.31",                  // fix type
      "GPGSA,A,3,14,09,22,18,19,24,06,21,03,31,,1.58,0.87,1.31",                   // slot lost
      "GPGSV,3,1,11,14,86,335,41,22,54,049,36,24,54,134,38",                       // 3 of 4 blocks
      "GPGSV,3,4,11,14,86,335,41",                                                 // 4 of 3
      "GPGSV,1,1,02,14,86,335,41,22,54,049,36,24,54,134,38",                       // 3 > 2 in view
      "GPGSV,1,1,01,14,86",                                                        // cut block
      "GPGSV,1,1,01,14,91,335,41",                                                 // elevation
      "GPGST,024603.00,3.2,6.6,4.7,47.3,5.8,5.6",                                  // cut
      "PMTK001,220",                                                               // no flag
      "PMTK001,220,4",                                                             // flag 4
      "gpgga,,,,,,,,,,,,,,",                                                       // address
  };
  for (const char* body : bodies) {
    EXPECT_EQ(error_of(sentence(body)), ErrorReason::malformed) << body;
  }
}

TEST(NmeaUnknown, OtherTypesAreCountedNotEmitted) {
  Parser parser;
  const auto items = parse_all(parser, sentence("GPGLL,3401.9764,N,11744.8274,W,145243.000,A,D") +
                                           sentence("PMTK705,AXN_1.30,0000,20090609,") +
                                           sentence("GPZDA,145243.00,03,06,2010,00,00"));
  EXPECT_TRUE(items.empty());
  EXPECT_EQ(parser.counters().unknown, 3U);
  EXPECT_EQ(parser.counters().frames, 0U);
}

TEST(NmeaPmtkAck, CommandAndFlag) {
  const auto ok = only<PmtkAck>(sentence("PMTK001,220,3"));
  EXPECT_EQ(ok.command, 220);
  EXPECT_EQ(ok.flag, AckFlag::success);
  EXPECT_STREQ(to_string(ok.flag), "success");
  EXPECT_EQ(only<PmtkAck>(sentence("PMTK001,314,2")).flag, AckFlag::failed);
  EXPECT_EQ(only<PmtkAck>(sentence("PMTK001,999,1")).flag, AckFlag::unsupported);
  EXPECT_EQ(only<PmtkAck>(sentence("PMTK001,0,0")).flag, AckFlag::invalid);
  EXPECT_STREQ(to_string(AckFlag::failed), "failed");
  EXPECT_STREQ(to_string(AckFlag::unsupported), "unsupported");
  EXPECT_STREQ(to_string(AckFlag::invalid), "invalid");
}

}  // namespace
}  // namespace fsae::drivers::nmea::test
