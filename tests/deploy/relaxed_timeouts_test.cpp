// The whole-car tests' relaxed timeouts are read from one file (tests/support/
// relaxed_timeouts.json); the reader turns each program's table into --set pairs and names the
// file and what was wrong for anything else.
#include "tests/support/relaxed_timeouts.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fsae::test {
namespace {

namespace fs = std::filesystem;

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".json");
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::string& program, const fs::path& file) {
  try {
    (void)relaxed_timeout_sets(program, file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(RelaxedTimeouts, EachProgramsTableBecomesSetPairs) {
  const fs::path f =
      write_file("relaxed", R"({"why": "x", "fsae-watchdog": {"a.b_s": 0.25, "c.d_s": 2},
                                              "fsae-sim": {"e.f_s": 0.3}})");
  const std::vector<std::string> w = relaxed_timeout_sets("fsae-watchdog", f);
  ASSERT_EQ(w.size(), 2U);
  EXPECT_EQ(w[0], "a.b_s=0.25");
  EXPECT_EQ(w[1], "c.d_s=2");
  EXPECT_EQ(relaxed_timeout_sets("fsae-sim", f), std::vector<std::string>{"e.f_s=0.3"});
  fs::remove(f);
}

TEST(RelaxedTimeouts, BadInputIsNamed) {
  EXPECT_NE(error_of("fsae-sim", "/nonexistent/relaxed.json").find("cannot open"),
            std::string::npos);
  const fs::path broken = write_file("relaxed-broken", "{\"fsae-sim\": ");
  EXPECT_NE(error_of("fsae-sim", broken).find("not a JSON object"), std::string::npos);
  const fs::path text = write_file("relaxed-text", R"({"fsae-sim": {"e.f_s": "slow"}})");
  EXPECT_NE(error_of("fsae-sim", text).find("fsae-sim.e.f_s is not a number"), std::string::npos);
  EXPECT_NE(error_of("fsae-control", text).find("no table for program 'fsae-control'"),
            std::string::npos);
  fs::remove(broken);
  fs::remove(text);
}

TEST(RelaxedTimeouts, TheCommittedFileHasBothPrograms) {
  // Run from the repository's root, as the whole-car tests are.
  EXPECT_FALSE(relaxed_timeout_sets("fsae-watchdog").empty());
  EXPECT_FALSE(relaxed_timeout_sets("fsae-sim").empty());
}

}  // namespace
}  // namespace fsae::test
