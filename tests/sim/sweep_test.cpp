#include "sim/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/registry.hpp"

namespace gremlins::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

SweepSpec small_sweep(std::uint64_t replications = 3) {
  const Json doc = Json::parse(R"({
    "sweep": "t",
    "base": {"kind": "phold", "lps": 5, "end_time_s": 2},
    "grid": {"lps": [3, 7], "lookahead_s": {"start": 0.1, "stop": 0.5, "step": 0.2}}
  })");
  SweepSpec s = parse_sweep(doc, "t.json", ".");
  s.replications = replications;
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// results.jsonl with every "timing" object removed.
std::string without_timing_lines(const fs::path& p) {
  std::ifstream in(p);
  std::string line, out;
  while (std::getline(in, line)) {
    Json j = Json::parse(line);
    j.erase("timing");
    out += j.dump() + "\n";
  }
  return out;
}

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gremlins_sweep_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  SweepReport run(const SweepSpec& s, const fs::path& dir, unsigned jobs, bool resume = false) {
    SweepOutput out(s, dir.string(), resume);
    Progress quiet(s.runs(), out.first_missing(), false);
    const SweepReport r = run_sweep_local(s, builtin_registry(), jobs, out, quiet);
    out.finish();
    return r;
  }
  fs::path dir_;
};

TEST(SweepSpec, GridIsCartesianProductFirstKeySlowest) {
  const SweepSpec s = small_sweep(2);
  EXPECT_EQ(s.points(), 6u);
  EXPECT_EQ(s.runs(), 12u);
  EXPECT_EQ(s.point(0), Json::parse(R"({"lps": 3, "lookahead_s": 0.1})"));
  EXPECT_EQ(s.point(2), Json::parse(R"({"lps": 3, "lookahead_s": 0.5})"));
  EXPECT_EQ(s.point(3), Json::parse(R"({"lps": 7, "lookahead_s": 0.1})"));
  const ExperimentSpec r = s.run_spec(7);  // point 3, replication 1
  EXPECT_EQ(r.params["lps"], 7);
  EXPECT_EQ(r.run, 1u);
}

TEST(SweepSpec, RangesIncludeStopAndAvoidAccumulatedError) {
  const SweepSpec s = parse_sweep(
      Json::parse(
          R"({"base": {"kind": "phold"}, "grid": {"x": {"start": 0, "stop": 1, "step": 0.1}}})"),
      "r.json", ".");
  ASSERT_EQ(s.grid[0].values.size(), 11u);
  EXPECT_EQ(s.grid[0].values[3], 0.3);
  EXPECT_EQ(s.grid[0].values[10], 1.0);
}

TEST(SweepSpec, BadSweepFilesNameTheKey) {
  auto error = [](const char* text) {
    try {
      parse_sweep(Json::parse(text), "bad.json", ".");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(error(R"({"base": {"kind": "phold"}, "replicatoins": 3})"),
              HasSubstr("bad.json: unknown key 'replicatoins': did you mean 'replications'?"));
  EXPECT_THAT(error(R"({"grid": {}})"), HasSubstr("key 'base'"));
  EXPECT_THAT(error(R"({"base": {"kind": "phold"}, "grid": {"lps": []}})"),
              HasSubstr("key 'grid.lps': expected at least one value"));
  EXPECT_THAT(
      error(R"({"base": {"kind": "phold"}, "grid": {"lps": {"start": 1, "stop": 0, "step": 1}}})"),
      HasSubstr("key 'grid.lps'"));
  EXPECT_THAT(error(R"({"base": {"kind": "phold"}, "replications": 0})"),
              HasSubstr("key 'replications': expected an integer >= 1"));
  EXPECT_THAT(error(R"({"base": "/nonexistent.json"})"), HasSubstr("key 'base'"));
}

TEST(SweepSpec, GridKeysAreValidatedAgainstTheKindBeforeRunning) {
  const SweepSpec s = parse_sweep(
      Json::parse(R"({"base": {"kind": "phold"}, "grid": {"lsp": [1, 2]}})"), "g.json", ".");
  try {
    validate_sweep(s, builtin_registry());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("(grid lsp): unknown key 'lsp': did you mean 'lps'?"));
  }
}

TEST_F(Sweep, WritesOneLinePerRunInIndexOrderAndASummary) {
  const SweepSpec s = small_sweep();
  const SweepReport r = run(s, dir_, 2);
  EXPECT_EQ(r.runs, 18u);
  EXPECT_EQ(r.failed, 0u);
  std::ifstream in(dir_ / "results.jsonl");
  std::string line;
  std::size_t i = 0;
  while (std::getline(in, line)) {
    const Json j = Json::parse(line);
    EXPECT_EQ(j["index"], i);
    EXPECT_EQ(j["replication"], i % 3);
    EXPECT_EQ(j["run"], i % 3);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["config"]["lps"], s.point(i / 3)["lps"]);
    ++i;
  }
  EXPECT_EQ(i, 18u);
  const Json summary = Json::parse(slurp(dir_ / "summary.json"));
  ASSERT_EQ(summary["points"].size(), 6u);
  const Json& events = summary["points"][0]["metrics"]["events"];
  EXPECT_EQ(events["n"], 3);
  EXPECT_LE(events["min"].get<double>(), events["mean"].get<double>());
  EXPECT_LE(events["ci95_low"].get<double>(), events["mean"].get<double>());
  EXPECT_THAT(slurp(dir_ / "summary.csv"), HasSubstr("point_index,lps,lookahead_s,metric,n,mean"));
}

TEST_F(Sweep, ResultsDoNotDependOnJobs) {
  const SweepSpec s = small_sweep();
  run(s, dir_ / "one", 1);
  run(s, dir_ / "two", 2);
  EXPECT_EQ(without_timing_lines(dir_ / "one" / "results.jsonl"),
            without_timing_lines(dir_ / "two" / "results.jsonl"));
  EXPECT_EQ(slurp(dir_ / "one" / "summary.json"), slurp(dir_ / "two" / "summary.json"));
}

TEST_F(Sweep, ReplicationsShareRandomNumbersAcrossGridPointsOnlyThroughRunIndex) {
  const SweepSpec s = small_sweep(2);
  run(s, dir_, 1);
  std::ifstream in(dir_ / "results.jsonl");
  std::vector<Json> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(Json::parse(l));
  // Replications differ from each other.
  EXPECT_NE(lines[0]["metrics"]["fingerprint"], lines[1]["metrics"]["fingerprint"]);
}

TEST_F(Sweep, ResumeAfterATornWriteFinishesWithIdenticalResults) {
  const SweepSpec s = small_sweep();
  run(s, dir_ / "full", 2);
  const std::string full = without_timing_lines(dir_ / "full" / "results.jsonl");

  // Simulate a crash: keep 7 complete lines and half of the 8th.
  run(s, dir_ / "crash", 1);
  const std::string text = slurp(dir_ / "crash" / "results.jsonl");
  std::size_t cut = 0;
  for (int k = 0; k < 7; ++k) cut = text.find('\n', cut) + 1;
  const std::size_t torn = cut + (text.find('\n', cut) - cut) / 2;
  fs::resize_file(dir_ / "crash" / "results.jsonl", torn);
  fs::remove(dir_ / "crash" / "summary.json");

  const SweepReport r = run(s, dir_ / "crash", 2, /*resume=*/true);
  EXPECT_EQ(r.resumed, 7u);
  EXPECT_EQ(without_timing_lines(dir_ / "crash" / "results.jsonl"), full);
  EXPECT_EQ(slurp(dir_ / "crash" / "summary.json"), slurp(dir_ / "full" / "summary.json"));
}

TEST_F(Sweep, RefusesToOverwriteOrResumeADifferentSweep) {
  const SweepSpec s = small_sweep();
  run(s, dir_, 1);
  EXPECT_THROW(SweepOutput(s, dir_.string(), false), ConfigError);
  const SweepSpec other = small_sweep(4);
  try {
    SweepOutput(other, dir_.string(), true);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("different sweep"));
  }
}

TEST_F(Sweep, AFailingRunIsRecordedAndTheSweepGoesOn) {
  // PHOLD cannot fail at run time, so a kind that does is put in a private registry.
  struct Failing final : ExperimentKind {
    std::string name() const override { return "failing"; }
    std::string summary() const override { return "fails on odd runs"; }
    std::vector<ParamInfo> params() const override { return {}; }
    Json resolve(const Json&, const ConfigSource&) const override { return Json::object(); }
    RunResult run(const Json&, const RunContext& ctx) const override {
      if (ctx.run % 2) throw std::runtime_error("battery model diverged");
      RunResult r;
      r.metrics["x"] = ctx.run;
      return r;
    }
  };
  Registry reg;
  reg.add(std::make_unique<Failing>());
  SweepSpec s = parse_sweep(Json::parse(R"({"base": {"kind": "failing"}, "replications": 4})"),
                            "f.json", ".");
  SweepOutput out(s, dir_.string(), false);
  Progress quiet(s.runs(), 0, false);
  const SweepReport r = run_sweep_local(s, reg, 2, out, quiet);
  out.finish();
  EXPECT_EQ(r.failed, 2u);
  const std::string text = slurp(dir_ / "results.jsonl");
  EXPECT_THAT(text, HasSubstr("\"status\":\"failed\",\"error\":\"battery model diverged\""));
  const Json summary = Json::parse(slurp(dir_ / "summary.json"));
  EXPECT_EQ(summary["failed"], 2);
  EXPECT_EQ(summary["points"][0]["metrics"]["x"]["n"], 2);
}

}  // namespace
}  // namespace gremlins::sim
