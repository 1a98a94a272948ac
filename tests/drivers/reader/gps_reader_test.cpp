// The GPS path on a pty with the test playing an MTK receiver: start-up rate configuration
// (acknowledged, refused, silent) and streamed fixes routed into a ring.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <string>
#include <thread>
#include <variant>

#include "drivers/nmea/nmea_parser.hpp"
#include "drivers/reader/device_reader.hpp"
#include "drivers/reader/mtk_configure.hpp"
#include "drivers/transport/serial_port.hpp"
#include "ipc/spsc_ring.hpp"
#include "tests/drivers/fake_tty.hpp"

namespace fsae::drivers {
namespace {

struct MtkReceiver : test::FakeTty {
  // Waits for a command line from the host, then answers with `reply` (if any).
  std::thread answer_once(std::string reply) const {
    return std::thread([this, reply] {
      std::string got;
      char c = 0;
      while (got.find('\n') == std::string::npos && ::read(master, &c, 1) == 1) got += c;
      if (!reply.empty()) (void)!::write(master, reply.data(), reply.size());
    });
  }
};

StreamLink gps_link(const std::string& tty) {
  return test::serial_link("gps", tty, 9600);
}

TEST(ReaderGps, RateIsConfiguredWhenTheReceiverAcknowledges) {
  MtkReceiver gps;
  StreamLink link = gps_link(gps.tty);
  nmea::Parser parser;
  // $PMTK001,220,3*30: success (checksum of "PMTK001,220,3" is 0x30).
  std::thread t = gps.answer_once("$GPGSA,A,1,,,,,,,,,,,,,,,*1E\r\n$PMTK001,220,3*30\r\n");
  const MtkConfigureResult r = configure_mtk_rate_blocking(link, parser, 200, 500, 3);
  t.join();
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.attempts, 1);
}

TEST(ReaderGps, RefusalIsReportedWithoutRetrying) {
  MtkReceiver gps;
  StreamLink link = gps_link(gps.tty);
  nmea::Parser parser;
  std::thread t = gps.answer_once("$PMTK001,220,2*31\r\n");  // valid command, but failed
  const MtkConfigureResult r = configure_mtk_rate_blocking(link, parser, 100, 500, 3);
  t.join();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_NE(r.error.find("gps: PMTK220,100 refused"), std::string::npos) << r.error;
}

TEST(ReaderGps, SilentReceiverFailsNamingTheDeviceAfterEveryAttempt) {
  MtkReceiver gps;
  StreamLink link = gps_link(gps.tty);
  nmea::Parser parser;
  const MtkConfigureResult r = configure_mtk_rate_blocking(link, parser, 200, 100, 2);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "gps: no $PMTK001 for PMTK220 within 100 ms (2 attempts)");
  EXPECT_FALSE(configure_mtk_rate_blocking(link, parser, 50, 100, 1).ok) << "50 ms is below 100";
}

TEST(ReaderGps, StreamedFixesArriveStampedInTheRing) {
  MtkReceiver gps;
  StreamLink link = gps_link(gps.tty);
  ASSERT_TRUE(link.open_blocking()) << link.last_error();
  nmea::Parser parser;
  ipc::SpscRing<std::variant<nmea::Rmc, nmea::Gga>, 8> ring;
  auto router = [&](std::int64_t t, const auto& m) { return stamp_and_push(ring, t, m); };
  DeviceReader reader(link, parser, router, 100);
  // The first RMC and GGA of the QStarz capture (shared/captures/qstarz-bt-q818.nmea).
  const std::string fixes =
      "$GPGGA,145243.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000*5F\r\n";
  ASSERT_EQ(::write(gps.master, fixes.data(), fixes.size()), static_cast<ssize_t>(fixes.size()));
  for (int i = 0; i < 10 && parser.counters().frames < 1; ++i) reader.step_blocking();
  std::variant<nmea::Rmc, nmea::Gga> item;
  ASSERT_TRUE(ring.try_pop(item));
  ASSERT_TRUE(std::holds_alternative<nmea::Gga>(item));
  const nmea::Gga& gga = std::get<nmea::Gga>(item);
  EXPECT_NEAR(gga.lat_deg, 34.03294, 1e-6);
  EXPECT_NEAR(gga.lon_deg, -117.74712333, 1e-6);
  EXPECT_GT(gga.rx_time_ns, 0);
}

}  // namespace
}  // namespace fsae::drivers
