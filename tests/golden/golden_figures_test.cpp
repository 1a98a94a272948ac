// The golden comparison on its own: what counts as moved, what the table says, what an update
// writes and refuses, and which golden files are refused with their reason.
#include "tests/golden/golden_figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace fsae::golden {
namespace {

Json file_with(const Json& figures, const Json& not_compared = Json::object()) {
  return Json{{"sources", Json::array({Json{{"name", "bench"},
                                            {"command", Json::array({"fsae-bench", "--json"})},
                                            {"exact_because", "fixed seeds, simulated time"},
                                            {"not_compared", not_compared},
                                            {"figures", figures}}})}};
}

const Json kFigures = {
    {"rms_m", {{"value", 0.25}, {"tolerance", 0}}},
    {"lap_s", {{"value", 22.8}, {"tolerance", 0.1}, {"reason", "one 10 ms cycle of jitter"}}},
    {"finished", {{"value", true}, {"tolerance", 0}}},
    {"standstill_deg", {{"value", nullptr}, {"tolerance", 0}}}};

using Flat = std::vector<std::pair<std::string, Json>>;

Flat as_committed() {
  return {{"rms_m", 0.25}, {"lap_s", 22.8}, {"finished", true}, {"standstill_deg", nullptr}};
}

Verdict verdict_of(const std::vector<Row>& rows, const std::string& figure) {
  for (const Row& r : rows) {
    if (r.figure == figure) return r.verdict;
  }
  ADD_FAILURE() << figure << " has no row";
  return Verdict::ok;
}

void set(Flat& m, const std::string& k, const Json& v) {
  for (auto& [name, value] : m) {
    if (name == k) value = v;
  }
}

TEST(GoldenCompare, TheCommittedValuesPassAndEveryFigureHasARow) {
  const Source s = parse_sources(file_with(kFigures)).at(0);
  const std::vector<Row> rows = compare(s, as_committed());
  EXPECT_EQ(rows.size(), 4U);
  EXPECT_TRUE(all_ok(rows));
}

TEST(GoldenCompare, AnExactFigureMovedByOneUlpIsMoved) {
  const Source s = parse_sources(file_with(kFigures)).at(0);
  Flat m = as_committed();
  set(m, "rms_m", std::nextafter(0.25, 1.0));
  const std::vector<Row> rows = compare(s, m);
  EXPECT_EQ(verdict_of(rows, "rms_m"), Verdict::moved);
  EXPECT_FALSE(all_ok(rows));
}

TEST(GoldenCompare, AToleranceIsSweptJustInsideAndJustOutside) {
  const Source s = parse_sources(file_with(kFigures)).at(0);
  // The committed 22.8 +- 0.1, written again here: 0.099 away passes, 0.101 away does not.
  for (const double d : {-0.099, 0.0, 0.099}) {
    Flat m = as_committed();
    set(m, "lap_s", 22.8 + d);
    EXPECT_EQ(verdict_of(compare(s, m), "lap_s"), Verdict::ok) << d;
  }
  for (const double d : {-0.101, 0.101, 1.0}) {
    Flat m = as_committed();
    set(m, "lap_s", 22.8 + d);
    EXPECT_EQ(verdict_of(compare(s, m), "lap_s"), Verdict::moved) << d;
  }
}

TEST(GoldenCompare, ANanAgainstANumberAndAFlippedBoolAreMoved) {
  const Source s = parse_sources(file_with(kFigures)).at(0);
  Flat m = as_committed();
  set(m, "standstill_deg", 1.5);
  set(m, "finished", false);
  const std::vector<Row> rows = compare(s, m);
  EXPECT_EQ(verdict_of(rows, "standstill_deg"), Verdict::moved);
  EXPECT_EQ(verdict_of(rows, "finished"), Verdict::moved);
}

TEST(GoldenCompare, AFigureNoLongerPrintedIsMissingAndANewOneIsNotInTheFile) {
  const Source s = parse_sources(file_with(kFigures, {{"step_us_p99", "wall-clock"}})).at(0);
  Flat m = as_committed();
  m.erase(m.begin());  // rms_m
  m.emplace_back("new_figure_m", 1.0);
  m.emplace_back("step_us_p99", 87.9);  // listed as not compared: no row
  const std::vector<Row> rows = compare(s, m);
  EXPECT_EQ(verdict_of(rows, "rms_m"), Verdict::missing);
  EXPECT_EQ(verdict_of(rows, "new_figure_m"), Verdict::unexpected);
  EXPECT_EQ(rows.size(), 5U);
}

TEST(GoldenCompare, TheTableNamesFigureCommittedMeasuredAndTolerance) {
  const Source s = parse_sources(file_with(kFigures)).at(0);
  Flat m = as_committed();
  set(m, "lap_s", 23.5);
  const std::string t = format_table(compare(s, m), true);
  for (const char* word : {"figure", "committed", "measured", "tolerance", "lap_s", "22.8", "23.5",
                           "+- 0.1", "MOVED"}) {
    EXPECT_NE(t.find(word), std::string::npos) << word << " in\n" << t;
  }
  EXPECT_EQ(t.find("rms_m"), std::string::npos) << "rows that passed are left out:\n" << t;
  EXPECT_NE(format_table(compare(s, m), false).find("rms_m"), std::string::npos);
}

TEST(GoldenUpdate, WritesTheValuesKeepsToleranceAndReasonAddsAndRemoves) {
  Json f = file_with(kFigures);
  Flat m = as_committed();
  set(m, "lap_s", 23.5);
  m.erase(m.begin());  // rms_m no longer printed
  m.emplace_back("new_figure_m", 1.0);
  const UpdateResult u = update_source(f, "bench", m);
  EXPECT_TRUE(u.refused.empty());
  EXPECT_EQ(u.changes.size(), 3U);
  const Json& figs = f["sources"][0]["figures"];
  EXPECT_EQ(figs["lap_s"]["value"], 23.5);
  EXPECT_EQ(figs["lap_s"]["tolerance"], 0.1);
  EXPECT_EQ(figs["lap_s"]["reason"], "one 10 ms cycle of jitter");
  EXPECT_FALSE(figs.contains("rms_m"));
  EXPECT_EQ(figs["new_figure_m"]["value"], 1.0);
  EXPECT_EQ(figs["new_figure_m"]["tolerance"], 0);
  // What it wrote now passes.
  EXPECT_TRUE(all_ok(compare(parse_sources(f).at(0), m)));
}

TEST(GoldenUpdate, APinnedFigureThatMovedIsRefusedAndKept) {
  Json figs = kFigures;
  figs["finished"]["pinned"] = "re-make the run";
  Json f = file_with(figs);
  Flat m = as_committed();
  set(m, "finished", false);
  const UpdateResult u = update_source(f, "bench", m);
  ASSERT_EQ(u.refused.size(), 1U);
  EXPECT_NE(u.refused[0].find("re-make the run"), std::string::npos) << u.refused[0];
  EXPECT_EQ(f["sources"][0]["figures"]["finished"]["value"], true);
}

void expect_refused(const Json& file, const std::string& words) {
  try {
    (void)parse_sources(file);
    ADD_FAILURE() << "accepted; expected an error with: " << words;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(GoldenFile, BadFilesAreRefusedNamingTheFigureAndWhatIsWrong) {
  Json f = kFigures;
  f["lap_s"].erase("reason");
  expect_refused(file_with(f), "figure lap_s: a tolerance needs its \"reason\"");
  f = kFigures;
  f["rms_m"]["tolerance"] = -0.1;
  expect_refused(file_with(f), "figure rms_m: tolerance");
  f = kFigures;
  f["finished"]["tolerance"] = 1;
  f["finished"]["reason"] = "why not";
  expect_refused(file_with(f), "figure finished: a tolerance on a value not a number");
  f = kFigures;
  f["rms_m"].erase("value");
  expect_refused(file_with(f), "figure rms_m: missing \"value\"");
  expect_refused(file_with(kFigures, {{"rms_m", "wall-clock"}}),
                 "figure rms_m: also listed as not compared");
  expect_refused(file_with(kFigures, {{"step_us", ""}}), "not_compared step_us: needs its reason");
  expect_refused(Json::object(), "top level: missing \"sources\"");
}

TEST(GoldenMeasured, TheLastJsonLineAfterATableOrTheWholeOutput) {
  EXPECT_EQ(measured_json("scenario  rms\npaper     0.2\n{\"a\": 1}\n")["a"], 1);
  EXPECT_EQ(measured_json("{\n  \"identical\": true,\n  \"cycles\": 855\n}\n")["cycles"], 855);
  EXPECT_THROW((void)measured_json("fsae-bench: crashed\n"), std::invalid_argument);
}

TEST(GoldenMeasured, NestedKeysAreJoinedWithDots) {
  const Flat f = flatten(Json{{"a", 1}, {"runs", {{"x", {{"lap_s", 2}}}}}});
  ASSERT_EQ(f.size(), 2U);
  EXPECT_EQ(f[1].first, "runs.x.lap_s");
  EXPECT_EQ(f[1].second, 2);
}

}  // namespace
}  // namespace fsae::golden
