// fsae-golden as a process, on its fastest source (the replay of the committed run, well under
// a second): the committed file passes; a copy with one figure moved fails and prints the
// table and how to update; --update on the copy writes the value back; a command that prints
// no JSON and a file that is not JSON are named, exit 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/shell_run.hpp"

namespace fsae::golden {
namespace {

namespace fs = std::filesystem;

class GoldenTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fsae-golden-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ifstream in("tests/golden/figures.json");
    file_ = nlohmann::ordered_json::parse(in);
  }
  void TearDown() override { fs::remove_all(dir_); }

  nlohmann::ordered_json& replay_figures() {
    for (auto& s : file_["sources"]) {
      if (s["name"] == "replay") return s["figures"];
    }
    throw std::runtime_error("no replay source in tests/golden/figures.json");
  }
  std::string write(const std::string& text) {
    const std::string p = (dir_ / "figures.json").string();
    std::ofstream(p) << text;
    return p;
  }
  test::ShellRun golden(const std::string& file, const std::string& extra = "") {
    return test::shell_run_blocking(std::string(FSAE_GOLDEN_BINARY) + " --bin-dir " + FSAE_BIN_DIR +
                                    " --only replay --file " + file + " " + extra + " 2>&1");
  }

  fs::path dir_;
  nlohmann::ordered_json file_;
};

TEST_F(GoldenTool, TheCommittedFilePasses) {
  const test::ShellRun r = golden("tests/golden/figures.json");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("as committed"), std::string::npos) << r.output;
}

TEST_F(GoldenTool, AMovedFigureFailsWithTheTableAndHowToUpdateAndUpdateWritesItBack) {
  const std::uint64_t cycles = replay_figures()["cycles"]["value"];
  replay_figures()["cycles"]["value"] = cycles + 1;
  const std::string path = write(file_.dump(2));
  const test::ShellRun r = golden(path);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  for (const std::string& word :
       {std::string("cycles"), std::to_string(cycles + 1), std::to_string(cycles),
        std::string("exact"), std::string("MOVED"), std::string("tests/golden/update"),
        std::string("same commit")}) {
    EXPECT_NE(r.output.find(word), std::string::npos) << word << " in\n" << r.output;
  }
  EXPECT_EQ(r.output.find("matched "), std::string::npos) << "only the moved row:\n" << r.output;

  const test::ShellRun u = golden(path, "--update");
  EXPECT_EQ(u.exit_code, 0) << u.output;
  EXPECT_NE(
      u.output.find("cycles: " + std::to_string(cycles + 1) + " -> " + std::to_string(cycles)),
      std::string::npos)
      << u.output;
  EXPECT_EQ(golden(path).exit_code, 0);
}

TEST_F(GoldenTool, ACommandThatPrintsNoJsonIsNamedWithItsStderr) {
  for (auto& s : file_["sources"]) {
    if (s["name"] == "replay") s["command"][1] = (dir_ / "no-such-run").string();
  }
  const test::ShellRun r = golden(write(file_.dump(2)));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("replay ("), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no JSON object"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fsae-replay:"), std::string::npos) << "its stderr:\n" << r.output;
}

TEST_F(GoldenTool, AFileThatIsNotJsonOrBreaksARuleIsNamed) {
  test::ShellRun r = golden(write("{ not json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("is not valid JSON"), std::string::npos) << r.output;
  replay_figures()["run_s"]["tolerance"] = 0.01;  // a tolerance with no reason
  r = golden(write(file_.dump(2)));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("figure run_s: a tolerance needs its \"reason\""), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace fsae::golden
