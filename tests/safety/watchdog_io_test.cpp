// Start-up errors of the key file, /proc/PID/stat parsing and the process probe on real
// children (running, stopped with SIGSTOP, killed, zombie, reaped).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "safety/link/key_file.hpp"
#include "safety/link/udp_socket.hpp"
#include "safety/watchdog/process_probe.hpp"

namespace fsae::safety {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("fsae_key_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

void write_file(const fs::path& p, std::size_t bytes, mode_t mode) {
  std::ofstream(p, std::ios::binary) << std::string(bytes, 'k');
  ::chmod(p.c_str(), mode);
}

std::string load_error(const fs::path& p) {
  try {
    (void)load_key_file(p.string());
  } catch (const KeyFileError& e) {
    return e.what();
  }
  return "";
}

TEST(SafetyKeyFile, GoodFileLoads) {
  TempDir d;
  write_file(d.path / "k", kKeyBytes, 0600);
  const LinkKey k = load_key_file((d.path / "k").string());
  EXPECT_EQ(k.bytes[0], 'k');
  EXPECT_EQ(k.bytes[31], 'k');
  write_file(d.path / "r", kKeyBytes, 0400);
  EXPECT_NO_THROW((void)load_key_file((d.path / "r").string()));
}

TEST(SafetyKeyFile, ErrorsNameThePathAndTheProblem) {
  TempDir d;
  const fs::path missing = d.path / "missing";
  EXPECT_NE(load_error(missing).find("key file '" + missing.string() + "': missing"),
            std::string::npos)
      << load_error(missing);
  write_file(d.path / "short", kKeyBytes - 1, 0600);
  EXPECT_NE(load_error(d.path / "short").find("is 31 bytes, expected 32"), std::string::npos);
  write_file(d.path / "long", kKeyBytes + 1, 0600);
  EXPECT_NE(load_error(d.path / "long").find("is 33 bytes"), std::string::npos);
  write_file(d.path / "open", kKeyBytes, 0644);
  EXPECT_NE(load_error(d.path / "open").find("mode 0644 is readable or writable by group"),
            std::string::npos)
      << load_error(d.path / "open");
  write_file(d.path / "group", kKeyBytes, 0620);
  EXPECT_NE(load_error(d.path / "group").find("mode 0620"), std::string::npos);
  fs::create_directories(d.path / "dir");
  ::chmod((d.path / "dir").c_str(), 0700);
  EXPECT_NE(load_error(d.path / "dir").find("not a regular file"), std::string::npos);
}

TEST(SafetyKeyFile, GenerateWritesAPrivateKeyAndNeverOverwrites) {
  TempDir d;
  const fs::path p = d.path / "new.key";
  generate_key_file(p.string());
  struct stat st {};
  ASSERT_EQ(::stat(p.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600U);
  EXPECT_EQ(st.st_size, static_cast<off_t>(kKeyBytes));
  const LinkKey a = load_key_file(p.string());
  EXPECT_THROW(generate_key_file(p.string()), KeyFileError);
  EXPECT_EQ(load_key_file(p.string()).bytes, a.bytes);
}

TEST(SafetyProcStat, ParsesStateAndStartTime) {
  std::uint64_t t = 0;
  const char* running = "123 (fsae-control) R 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 4242 9";
  EXPECT_EQ(parse_proc_stat(running, std::strlen(running), t), ControlProcess::running);
  EXPECT_EQ(t, 4242U);
  const char* tricky = "9 (a) b) T) t 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 77 x";
  EXPECT_EQ(parse_proc_stat(tricky, std::strlen(tricky), t), ControlProcess::stopped);
  EXPECT_EQ(t, 77U);
  for (char c : {'T', 't'}) {
    std::string s = std::string("1 (x) ") + c + " 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 5";
    EXPECT_EQ(parse_proc_stat(s.c_str(), s.size(), t), ControlProcess::stopped) << c;
  }
  for (char c : {'Z', 'X', 'x'}) {
    std::string s = std::string("1 (x) ") + c + " 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 5";
    EXPECT_EQ(parse_proc_stat(s.c_str(), s.size(), t), ControlProcess::dead) << c;
  }
  for (char c : {'S', 'D', 'I'}) {
    std::string s = std::string("1 (x) ") + c + " 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 5";
    EXPECT_EQ(parse_proc_stat(s.c_str(), s.size(), t), ControlProcess::running) << c;
  }
  const char* cut = "1 (x) R 1 2 3";
  EXPECT_EQ(parse_proc_stat(cut, std::strlen(cut), t), ControlProcess::unknown);
  EXPECT_EQ(parse_proc_stat("1 (x", 4, t), ControlProcess::unknown);
  EXPECT_EQ(parse_proc_stat("", 0, t), ControlProcess::unknown);
}

template <class Pred>
bool eventually(Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

TEST(SafetyProcessProbe, TellsRunningStoppedAndDeadApart) {
  ProcessProbe probe;
  EXPECT_EQ(probe.probe(0), ControlProcess::unknown);
  EXPECT_EQ(probe.probe(::getpid()), ControlProcess::running);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    for (;;) ::pause();
  }
  EXPECT_EQ(probe.probe(child), ControlProcess::running);
  ::kill(child, SIGSTOP);
  EXPECT_TRUE(eventually([&] { return probe.probe(child) == ControlProcess::stopped; }));
  ::kill(child, SIGCONT);
  EXPECT_TRUE(eventually([&] { return probe.probe(child) == ControlProcess::running; }));
  ::kill(child, SIGKILL);
  // Not yet reaped: a zombie is dead too.
  EXPECT_TRUE(eventually([&] { return probe.probe(child) == ControlProcess::dead; }));
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_EQ(probe.probe(child), ControlProcess::dead);
}

TEST(SafetyUdp, BadAddressesAreNamed) {
  EXPECT_THROW((void)make_address("not-an-ip", 1), UdpError);
  EXPECT_THROW((void)make_address("127.0.0.1", 70000), UdpError);
  UdpSocket a{"127.0.0.1", 0};
  try {
    UdpSocket b{"127.0.0.1", a.port()};
    FAIL() << "second bind should fail";
  } catch (const UdpError& e) {
    EXPECT_NE(std::string(e.what()).find("udp bind 127.0.0.1:" + std::to_string(a.port())),
              std::string::npos);
  }
  UdpPeer nobody;
  std::array<std::uint8_t, 1> one{};
  EXPECT_FALSE(a.send_to(nobody, one));
}

}  // namespace
}  // namespace fsae::safety
