#include "basestation/key_input.hpp"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstring>

namespace fsae::basestation {

static_assert(sizeof(termios) <= 64);

KeyInput::KeyInput() {
  terminal_ = ::isatty(STDIN_FILENO) == 1;
  if (!terminal_) return;
  termios t{};
  if (::tcgetattr(STDIN_FILENO, &t) != 0) return;
  std::memcpy(saved_, &t, sizeof t);
  restore_ = true;
  // No line buffering and no echo; keep ISIG so Ctrl-C still reaches our handler (a STOP).
  t.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  ::tcsetattr(STDIN_FILENO, TCSANOW, &t);
}

KeyInput::~KeyInput() {
  if (!restore_) return;
  termios t{};
  std::memcpy(&t, saved_, sizeof t);
  ::tcsetattr(STDIN_FILENO, TCSANOW, &t);
}

bool KeyInput::try_read(char& c) noexcept {
  if (closed_) return false;
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (::poll(&p, 1, 0) <= 0) return false;
  const ssize_t n = ::read(STDIN_FILENO, &c, 1);
  if (n == 0) closed_ = true;  // end of a pipe: no more keys, nothing else changes
  return n == 1;
}

}  // namespace fsae::basestation
