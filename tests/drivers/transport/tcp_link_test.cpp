// The TCP transport against a loopback server: connect, stream, peer closes, reconnect.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <string>

#include "drivers/transport/stream_link.hpp"
#include "drivers/transport/tcp_client.hpp"
#include "tests/drivers/loopback_listener.hpp"

namespace fsae::drivers {
namespace {

constexpr std::int64_t kMs = 1'000'000;

using Listener = test::LoopbackListener;

StreamLink make_link(std::uint16_t port) {
  TcpSettings s{"127.0.0.1", port, 500};
  return StreamLink(
      "lidar", [s](std::string& e) { return connect_tcp(s, e); },
      BackoffParams{50 * kMs, 200 * kMs});
}

std::string read_text(StreamLink& link, int timeout_ms) {
  std::array<std::uint8_t, 256> buf{};
  const ReadResult r = link.read_blocking(buf, timeout_ms);
  if (r.status != ReadStatus::data) return {};
  return std::string(reinterpret_cast<const char*>(buf.data()), r.bytes);
}

TEST(TransportTcpLink, StreamsAndReconnectsAfterThePeerCloses) {
  Listener server;
  StreamLink link = make_link(server.port);
  ASSERT_TRUE(link.open_blocking()) << link.last_error();
  int peer = server.accept_one();
  ASSERT_GE(peer, 0);
  ASSERT_EQ(::write(peer, "\xAF\xFE\xC0\xC2", 4), 4);
  EXPECT_EQ(read_text(link, 500), "\xAF\xFE\xC0\xC2");

  ::close(peer);  // the sensor drops the connection
  std::array<std::uint8_t, 16> buf{};
  EXPECT_EQ(link.read_blocking(buf, 500).status, ReadStatus::closed);
  EXPECT_EQ(link.counters().disconnects, 1U);

  // The listener still accepts: the link reconnects once its back-off has passed.
  for (int i = 0; i < 10 && link.state() != LinkState::open; ++i) (void)link.read_blocking(buf, 50);
  ASSERT_EQ(link.state(), LinkState::open) << link.last_error();
  EXPECT_EQ(link.counters().reconnects, 1U);
  peer = server.accept_one();
  ASSERT_EQ(::write(peer, "ok", 2), 2);
  EXPECT_EQ(read_text(link, 500), "ok");
  ::close(peer);
}

TEST(TransportTcpLink, RefusedConnectNamesHostAndPort) {
  std::uint16_t port = 0;
  {
    Listener l;  // bind then close: the port is now (almost certainly) refused
    port = l.port;
  }
  std::string error;
  EXPECT_LT(connect_tcp(TcpSettings{"127.0.0.1", port, 200}, error), 0);
  EXPECT_NE(error.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << error;
  EXPECT_NE(error.find("refused"), std::string::npos) << error;
}

TEST(TransportTcpLink, WriteWhileClosedFailsAndCounts) {
  StreamLink link = make_link(1);
  const std::uint8_t b = 0;
  EXPECT_FALSE(link.write_all_blocking({&b, 1}, 10));
  EXPECT_EQ(link.counters().write_failures, 1U);
}

}  // namespace
}  // namespace fsae::drivers
