#include "tests/mission/lowlevel_link.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fsae::mission {

LowLevelLink::LowLevelLink(std::string sim_tty, std::string link_path)
    : sim_tty_(std::move(sim_tty)), link_path_(std::move(link_path)) {
  plug();
  thread_ = std::thread([this] { run(); });
}

LowLevelLink::~LowLevelLink() {
  stop_.store(true);
  thread_.join();
  cut();
}

bool LowLevelLink::open_sim_tty() {
  // Close-on-exec: a process the mission starts later (a restarted fsae-control) would
  // otherwise inherit this end and hold the sim's tty open, so closing it here would not hang
  // it up and the Arduino would never reset (its e-brake stayed latched after a restart).
  sim_fd_ = ::open(sim_tty_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (sim_fd_ < 0) return false;
  termios t{};
  if (::tcgetattr(sim_fd_, &t) == 0) {
    ::cfmakeraw(&t);
    ::tcsetattr(sim_fd_, TCSANOW, &t);
  }
  return true;
}

void LowLevelLink::plug() {
  std::lock_guard lock(mutex_);
  if (!open_sim_tty()) {
    throw std::runtime_error("low-level link: cannot open " + sim_tty_ + ": " +
                             std::strerror(errno));
  }
  pty_ = std::make_unique<sim::app::PtyDevice>("lowlevel-link");
  // Re-pointed atomically, so fsae-control's reopen finds either the old path or the new one.
  const std::string tmp = link_path_ + ".tmp";
  std::filesystem::remove(tmp);
  std::filesystem::create_symlink(pty_->slave_path(), tmp);
  std::filesystem::rename(tmp, link_path_);
}

void LowLevelLink::cut() {
  std::lock_guard lock(mutex_);
  pty_.reset();
  if (sim_fd_ >= 0) ::close(sim_fd_);
  sim_fd_ = -1;
}

void LowLevelLink::restore() {
  cut();
  plug();
}

void LowLevelLink::run() {
  std::uint8_t buf[1024];
  std::string bytes;
  while (!stop_.load()) {
    {
      std::lock_guard lock(mutex_);
      if (pty_ && sim_fd_ >= 0) {
        if (pty_->poll_opened()) {
          // fsae-control opened the port: on the car that resets the Arduino (its USB serial
          // chip pulses DTR), so the far end is reopened too, which fsae-sim treats the same.
          ::close(sim_fd_);
          ::usleep(5000);  // several of fsae-sim's 1 ms ticks, so it sees the hang-up
          if (!open_sim_tty()) continue;  // fsae-sim gone: the cable leads nowhere
          resets_.fetch_add(1);
          std::fprintf(
              stderr,
              "mission: low-level link: fsae-control opened the port, the Arduino resets\n");
        }
        for (std::size_t n; (n = pty_->read_some(buf)) > 0;) {
          to_arduino_.fetch_add(n);
          for (std::size_t done = 0; done < n;) {
            const ssize_t w = ::write(sim_fd_, buf + done, n - done);
            if (w <= 0) break;  // the sim's tty is full or gone: the cable loses it
            done += static_cast<std::size_t>(w);
          }
        }
        for (ssize_t n; (n = ::read(sim_fd_, buf, sizeof buf)) > 0;) {
          bytes.assign(reinterpret_cast<const char*>(buf), static_cast<std::size_t>(n));
          pty_->write(bytes);
        }
      }
    }
    // 0.2 ms: the Arduino's 115200-baud bytes arrive 87 us apart; a command line of ~6 bytes
    // is late by at most one wait.
    ::usleep(200);
  }
}

}  // namespace fsae::mission
