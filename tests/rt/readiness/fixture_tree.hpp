#pragma once
// A fixture tree copied into a fresh temporary directory (removed at the end), so a test may
// change a file. A broken_* tree other than broken_missing is an overlay on well_tuned
// (fixtures/README.md).

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace fsae::rt::test {

class FixtureTree {
 public:
  explicit FixtureTree(const std::string& name) {
    static std::atomic<int> counter{0};
    const std::filesystem::path fixtures = FSAE_READINESS_FIXTURES;
    root_ =
        std::filesystem::temp_directory_path() / ("fsae_readiness_" + std::to_string(::getpid()) +
                                                  "_" + std::to_string(counter++) + "_" + name);
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    if (!std::filesystem::is_directory(fixtures / name)) {
      throw std::invalid_argument("no fixture tree " + (fixtures / name).string());
    }
    const auto options = std::filesystem::copy_options::recursive |
                         std::filesystem::copy_options::overwrite_existing;
    const bool overlay = name.rfind("broken_", 0) == 0 && name != "broken_missing";
    if (overlay) std::filesystem::copy(fixtures / "well_tuned", root_, options);
    std::filesystem::copy(fixtures / name, root_, options);
  }
  ~FixtureTree() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  FixtureTree(const FixtureTree&) = delete;
  FixtureTree& operator=(const FixtureTree&) = delete;

  [[nodiscard]] const std::filesystem::path& root() const noexcept { return root_; }
  void write(const std::string& relative, const std::string& text) const {
    const auto path = root_ / relative;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::trunc) << text << "\n";
  }
  void remove(const std::string& relative) const { std::filesystem::remove_all(root_ / relative); }

 private:
  std::filesystem::path root_;
};

}  // namespace fsae::rt::test
