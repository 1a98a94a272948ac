#pragma once
// Keys from stdin without blocking: a terminal is put in raw mode (restored on destruction);
// a pipe is read as it is, so scripts and tests can type too.

namespace fsae::basestation {

class KeyInput {
 public:
  KeyInput();
  ~KeyInput();
  KeyInput(const KeyInput&) = delete;
  KeyInput& operator=(const KeyInput&) = delete;

  // One waiting key; false when none is waiting or stdin is closed.
  [[nodiscard]] bool try_read(char& c) noexcept;
  [[nodiscard]] bool is_terminal() const noexcept { return terminal_; }

 private:
  bool terminal_ = false;
  bool closed_ = false;
  bool restore_ = false;
  unsigned char saved_[64];  // struct termios, kept opaque here
};

}  // namespace fsae::basestation
