#include "sim/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "sim/registry.hpp"
#include "sim/runner.hpp"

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

TEST_F(Sweep, AKeyGivenTwiceInTheSweepFileOrItsBaseFileIsAnError) {
  fs::create_directories(dir_);
  const auto error = [](const fs::path& p) {
    try {
      load_sweep(p.string());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto write = [](const fs::path& p, const char* text) { std::ofstream(p) << text; };
  write(dir_ / "s.json",
        "{\"base\": {\"kind\": \"phold\"},\n \"replications\": 2,\n \"replications\": 3}");
  EXPECT_EQ(error(dir_ / "s.json"), (dir_ / "s.json").string() +
                                        ": duplicate key 'replications' at line 3, column 2 "
                                        "(first at line 2, column 2)");
  write(dir_ / "b.json", R"({"kind": "phold", "lps": 3, "lps": 4})");
  write(dir_ / "t.json", R"({"base": "b.json", "grid": {"lps": [1, 2]}})");
  EXPECT_THAT(
      error(dir_ / "t.json"),
      HasSubstr("b.json: duplicate key 'lps' at line 1, column 29 (first at line 1, column 19)"));
  write(dir_ / "g.json", R"({"base": {"kind": "phold"}, "grid": {"lps": [1], "lps": [2]}})");
  EXPECT_THAT(error(dir_ / "g.json"), HasSubstr("g.json: duplicate key 'grid.lps'"));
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

TEST_F(Sweep, RunsStoppedByTheirBoundsAreFailedLinesNamingTheBound) {
  const SweepSpec s = parse_sweep(Json::parse(R"({"base": {"kind": "phold", "lps": 10},
    "grid": {"end_time_s": [1, 2000]}, "max_events": 5000})"),
                                  "b.json", ".");
  run(s, dir_, 2);
  std::ifstream in(dir_ / "results.jsonl");
  std::vector<Json> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(Json::parse(l));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["status"], "ok");
  EXPECT_EQ(lines[1]["status"], "failed");
  EXPECT_EQ(lines[1]["stopped"], "max_events");
  EXPECT_EQ(lines[1]["error"], "stopped by max_events after 5000 events");

  const SweepSpec w = parse_sweep(Json::parse(R"({"base": {"kind": "phold", "lps": 1000,
    "end_time_s": 100000}, "max_wall_s": 1e-6})"),
                                  "w.json", ".");
  run(w, dir_ / "wall", 1);
  const Json line = Json::parse(slurp(dir_ / "wall" / "results.jsonl"));
  EXPECT_EQ(line["status"], "failed");
  EXPECT_EQ(line["stopped"], "max_wall_s");
}

// --- designs ------------------------------------------------------------------------

std::string sweep_error(const char* text, const Registry* reg = nullptr) {
  try {
    parse_sweep(Json::parse(text), "bad.json", ".", reg);
  } catch (const ConfigError& e) {
    return std::string(e.what());
  }
  return std::string();
}

TEST(SweepDesign, SaltelliSchemeHasSamplesTimesKeysPlusTwoPoints) {
  const SweepSpec s = parse_sweep(Json::parse(R"({
    "base": {"kind": "ishigami"},
    "design": {"method": "sobol", "samples": 8},
    "ranges": {"x1": {"lo": -1, "hi": 1}, "x2": {"lo": 0, "hi": 2}},
    "analysis": {"sensitivity": true}, "replications": 3})"),
                                  "d.json", ".");
  EXPECT_EQ(s.points(), 8u * 4u);
  EXPECT_EQ(s.runs(), 8u * 4u * 3u);
  // Sample 0: A_0 = Sobol point 1 of 4 dimensions (0.5, ...), B_0 its last two columns.
  const Json a = s.point(0), b = s.point(1), ab1 = s.point(2), ab2 = s.point(3);
  EXPECT_EQ(a["x1"], 0.0);  // -1 + 0.5 * 2
  EXPECT_EQ(ab1["x1"], b["x1"]);
  EXPECT_EQ(ab1["x2"], a["x2"]);
  EXPECT_EQ(ab2["x1"], a["x1"]);
  EXPECT_EQ(ab2["x2"], b["x2"]);
  // Run 5 is point 5 / 3 = 1 (B_0), replication 2.
  EXPECT_EQ(s.run_spec(5).params["x1"], b["x1"]);
  EXPECT_EQ(s.run_spec(5).run, 2u);
}

TEST(SweepDesign, IntegerKeysAreRoundedAndChoicesPickedByIndex) {
  const SweepSpec s = parse_sweep(Json::parse(R"({
    "base": {"kind": "phold", "end_time_s": 1},
    "design": {"method": "lhs", "samples": 20},
    "ranges": {"lps": {"lo": 1, "hi": 50}, "quantum_s": [0, 0.001, 0.01]}})"),
                                  "d.json", ".");
  std::set<double> quanta;
  for (std::size_t p = 0; p < s.points(); ++p) {
    const Json pt = s.point(p);
    ASSERT_TRUE(pt["lps"].is_number_integer()) << pt.dump();
    EXPECT_GE(pt["lps"].get<int>(), 1);
    EXPECT_LE(pt["lps"].get<int>(), 50);
    quanta.insert(pt["quantum_s"].get<double>());
  }
  EXPECT_EQ(quanta, (std::set<double>{0, 0.001, 0.01}));
  validate_sweep(s, builtin_registry());  // every point resolves: the rounding made integers
}

// A kind with a key that holds one value per behaviour set.
struct PerSet final : ExperimentKind {
  std::string name() const override { return "per_set"; }
  std::string summary() const override { return "sums its per-set rates"; }
  std::vector<ParamInfo> params() const override { return {}; }
  Json resolve(const Json& p, const ConfigSource&) const override {
    return Json{{"rate", p.value("rate", Json::parse("[1.0, 1.0, 1.0]"))}};
  }
  RunResult run(const Json& c, const RunContext&) const override {
    RunResult r;
    double sum = 0;
    for (const auto& v : c["rate"]) sum += v.get<double>();
    r.metrics["sum"] = sum;
    r.metrics["ok"] = sum < 6;
    r.metrics["maybe"] = sum < 3 ? Json() : Json(sum);
    return r;
  }
};

TEST(SweepDesign, AScalarOnAPerSetKeyAppliesToEverySet) {
  Registry reg;
  reg.add(std::make_unique<PerSet>());
  const SweepSpec s = parse_sweep(Json::parse(R"({"base": {"kind": "per_set"},
    "design": {"method": "random", "samples": 4}, "ranges": {"rate": {"lo": 0, "hi": 4}}})"),
                                  "d.json", ".", &reg);
  const Json pt = s.point(2);
  ASSERT_TRUE(pt["rate"].is_array());
  ASSERT_EQ(pt["rate"].size(), 3u);
  EXPECT_EQ(pt["rate"][0], pt["rate"][2]);
}

TEST(SweepDesign, SetsRestrictAPerSetRangeToThoseSets) {
  Registry reg;
  reg.add(std::make_unique<PerSet>());
  const SweepSpec s = parse_sweep(Json::parse(R"({"base": {"kind": "per_set", "rate": [9, 1, 1]},
    "design": {"method": "random", "samples": 4},
    "ranges": {"rate": {"lo": 2, "hi": 4, "sets": [2, 3]}}})"),
                                  "d.json", ".", &reg);
  for (std::size_t p = 0; p < s.points(); ++p) {
    const Json pt = s.point(p);
    ASSERT_EQ(pt["rate"].size(), 3u);
    EXPECT_EQ(pt["rate"][0].get<double>(), 9.0);  // set 1 keeps the base's value
    EXPECT_GE(pt["rate"][1].get<double>(), 2.0);
    EXPECT_EQ(pt["rate"][1], pt["rate"][2]);
  }
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "per_set"}, "design": {"method": "random",
    "samples": 4}, "ranges": {"rate": {"lo": 2, "hi": 4, "sets": [4]}}})",
                          &reg),
              HasSubstr("key 'ranges.rate.sets': expected set numbers from 1 to 3"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "per_set"}, "design": {"method": "random",
    "samples": 4}, "ranges": {"rate": {"lo": 2, "hi": 4, "sets": [2, 2]}}})",
                          &reg),
              HasSubstr("key 'ranges.rate.sets': expected distinct set numbers"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "random",
    "samples": 4}, "ranges": {"x1": {"lo": 2, "hi": 4, "sets": [1]}}})"),
              HasSubstr("key 'ranges.x1.sets': expected a key that holds one value per "
                        "behaviour set"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "random",
    "samples": 4}, "ranges": {"x1": {"lo": 2, "hi": 4, "sets": []}}})"),
              HasSubstr("key 'ranges.x1.sets': expected a non-empty list"));
}

TEST(SweepDesign, BadDesignsAreRejectedWithTheKeyPath) {
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "sobol",
    "samples": 8}, "ranges": {"x1": {"lo": 1, "hi": 1}}})"),
              HasSubstr("key 'ranges.x1': expected lo < hi"));
  EXPECT_THAT(
      sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "sobol",
    "samples": 8}, "ranges": {"a": {"lo": 0, "hi": 10, "log": true}}})"),
      HasSubstr("key 'ranges.a.lo': expected a number > 0 (a log range cannot reach zero)"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "sobol",
    "samples": 8}})"),
              HasSubstr("key 'ranges': expected at least one ranged key"));
  EXPECT_THAT(
      sweep_error(R"({"base": {"kind": "ishigami"}, "ranges": {"x1": {"lo": 0, "hi": 1}}})"),
      HasSubstr("key 'design'"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "lhs",
    "samples": 8}, "ranges": {"x1": {"lo": 0, "hi": 1}}, "analysis": {"sensitivity": true}})"),
              HasSubstr("key 'analysis.sensitivity': expected design.method \"sobol\""));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "sobol",
    "samples": 18446744073709551615}, "ranges": {"x1": {"lo": 0, "hi": 1}}})"),
              HasSubstr("key 'design.samples': expected at most"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "sobol",
    "samples": 30000000}, "ranges": {"x1": {"lo": 0, "hi": 1}}, "analysis": {"sensitivity": true}})"),
              HasSubstr("key 'design.samples'"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "sobol",
    "samples": 1000}, "ranges": {"x1": {"lo": 0, "hi": 1}}, "replications": 1000000})"),
              HasSubstr("key 'replications': expected at most 1e8 runs in all"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "design": {"method": "sobl",
    "samples": 8}, "ranges": {"x1": {"lo": 0, "hi": 1}}})"),
              HasSubstr("did you mean \"sobol\"?"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "grid": {"x1": [0]},
    "design": {"method": "sobol", "samples": 8}, "ranges": {"x1": {"lo": 0, "hi": 1}}})"),
              HasSubstr("key 'ranges.x1': expected a key that is not also in the grid"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "design": {"method": "random",
    "samples": 8}, "ranges": {"lps": {"lo": 1.2, "hi": 1.8}}})"),
              HasSubstr("key 'ranges.lps': expected a range that holds an integer"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "design": {"method": "random",
    "samples": 8}, "ranges": {"lps": {"lo": 1, "hi": 1e30}}})"),
              HasSubstr("key 'ranges.lps': expected an integer range within +-9.2e18"));
}

TEST(SweepSpec, GridSizesAndIntegerRangesThatOverflowAreRejected) {
  // 7 axes of 1000 values: 1e21 points, past int64 and size_t.
  std::string grid;
  for (int k = 0; k < 7; ++k) {
    grid += (k ? ", " : "") + std::string("\"k") + std::to_string(k) +
            "\": {\"start\": 1, \"stop\": 1000, \"step\": 1}";
  }
  EXPECT_THAT(sweep_error(("{\"base\": {\"kind\": \"phold\"}, \"grid\": {" + grid + "}}").c_str()),
              HasSubstr("key 'grid': expected at most 1e8 points in all"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "grid": {"lps":
    {"start": 9223372036854775000, "stop": 9223372036854775807, "step": 100}}})"),
              HasSubstr("key 'grid.lps': expected an integer range within +-9.2e18"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "grid": {"lps":
    {"start": 1, "stop": 5, "step": 18446744073709551615}}})"),
              HasSubstr("key 'grid.lps'"));
}

TEST_F(Sweep, SensitivityPerGridPointOnReplicationMeansAndIdenticalForAnyJobs) {
  const SweepSpec s = parse_sweep(Json::parse(R"({
    "base": {"kind": "ishigami"}, "seed": 3, "replications": 2,
    "grid": {"b": [0.1, 0.0]},
    "design": {"method": "sobol", "samples": 64, "scramble": "digital_shift"},
    "ranges": {"x1": {"lo": -3.141592653589793, "hi": 3.141592653589793},
               "x2": {"lo": -3.141592653589793, "hi": 3.141592653589793},
               "x3": {"lo": -3.141592653589793, "hi": 3.141592653589793}},
    "analysis": {"sensitivity": true, "bootstrap": 50}})"),
                                  "d.json", ".");
  run(s, dir_ / "one", 1);
  run(s, dir_ / "two", 2);
  EXPECT_EQ(without_timing_lines(dir_ / "one" / "results.jsonl"),
            without_timing_lines(dir_ / "two" / "results.jsonl"));
  EXPECT_EQ(slurp(dir_ / "one" / "summary.json"), slurp(dir_ / "two" / "summary.json"));
  const Json summary = Json::parse(slurp(dir_ / "one" / "summary.json"));
  EXPECT_EQ(summary["runs"], 2 * 64 * 5 * 2);
  ASSERT_EQ(summary["sensitivity_by_point"].size(), 2u);
  EXPECT_FALSE(summary.contains("sensitivity"));
  const Json& b01 = summary["sensitivity_by_point"][0];
  EXPECT_EQ(b01["point"], Json::parse(R"({"b": 0.1})"));
  const Json& x1 = b01["sensitivity"]["y"]["x1"];
  EXPECT_LE(x1["total_ci95"][0].get<double>(), x1["total"].get<double>());
  EXPECT_GE(x1["total_ci95"][1].get<double>(), x1["total"].get<double>());
  // Without the x3 term (b = 0) x3 has no effect at all: both of its indices are exactly 0.
  const Json& x3 = summary["sensitivity_by_point"][1]["sensitivity"]["y"]["x3"];
  EXPECT_EQ(x3["first"].get<double>(), 0.0);
  EXPECT_EQ(x3["total"].get<double>(), 0.0);
  EXPECT_THAT(slurp(dir_ / "one" / "summary.csv"),
              HasSubstr("point_index,b,x1,x2,x3,metric,n,mean"));
}

TEST_F(Sweep, BooleansAreRatesAndNullsAreMissing) {
  Registry reg;
  reg.add(std::make_unique<PerSet>());
  const SweepSpec s = parse_sweep(Json::parse(R"({"base": {"kind": "per_set"},
    "design": {"method": "sobol", "samples": 16}, "ranges": {"rate": {"lo": 0, "hi": 4}},
    "analysis": {"sensitivity": true, "bootstrap": 10}})"),
                                  "d.json", ".", &reg);
  SweepOutput out(s, dir_.string(), false);
  Progress quiet(s.runs(), 0, false);
  run_sweep_local(s, reg, 2, out, quiet);
  out.finish();
  const Json summary = Json::parse(slurp(dir_ / "summary.json"));
  std::size_t nulls = 0, oks = 0;
  for (const auto& p : summary["points"]) {
    const double sum = 3 * p["point"]["rate"][0].get<double>();
    const Json& m = p["metrics"];
    EXPECT_EQ(m["ok"]["mean"].get<double>(), sum < 6 ? 1.0 : 0.0);
    EXPECT_EQ(m["maybe"]["missing"].get<int>(), sum < 3 ? 1 : 0);
    nulls += sum < 3;
    oks += sum < 6;
  }
  EXPECT_GT(nulls, 0u);
  EXPECT_EQ(summary["sensitivity"]["maybe"], Json({{"nulls", nulls}}));
  EXPECT_TRUE(summary["sensitivity"]["ok"]["rate"]["first"].is_number());
  // One key explains everything: both indices near 1 (16 samples).
  EXPECT_NEAR(summary["sensitivity"]["sum"]["rate"]["first"].get<double>(), 1.0, 0.3);
  EXPECT_NEAR(summary["sensitivity"]["sum"]["rate"]["total"].get<double>(), 1.0, 0.3);
}

// --- arms ---------------------------------------------------------------------------

// Three arms under a grid of two lookaheads: a (2 x 2 points, 3 replications), b (2 x 1
// points, the sweep's 2 replications), c (2 x 3 points, 1 replication).
const char* const kArmsSweep = R"({
  "sweep": "arms",
  "base": {"kind": "phold", "lps": 5, "end_time_s": 2},
  "grid": {"lookahead_s": [0.1, 0.5]},
  "replications": 2,
  "arms": [
    {"name": "a", "set": {"quantum_s": 0}, "grid": {"lps": [3, 7]}, "replications": 3},
    {"name": "b", "set": {"lps": 3}},
    {"name": "c", "grid": {"lps": {"start": 1, "stop": 3, "step": 1}}, "replications": 1}
  ]})";

TEST(SweepArms, RunsAreNumberedArmByArmWithEachArmsReplications) {
  const SweepSpec s = parse_sweep(Json::parse(kArmsSweep), "arms.json", ".");
  ASSERT_EQ(s.arms.size(), 3u);
  EXPECT_EQ(s.points(), 4u + 2u + 6u);
  EXPECT_EQ(s.runs(), 4u * 3 + 2u * 2 + 6u * 1);
  // Arm a: runs 0-11, points 0-3; arm b: runs 12-15, points 4-5; arm c: runs 16-21.
  const std::vector<std::size_t> point_of_run{0, 0, 0, 1, 1, 1, 2, 2, 2, 3,  3,
                                              3, 4, 4, 5, 5, 6, 7, 8, 9, 10, 11};
  const std::vector<std::size_t> rep_of_run{0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1,
                                            2, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < s.runs(); ++i) {
    EXPECT_EQ(s.point_of_run(i), point_of_run[i]) << i;
    EXPECT_EQ(s.replication_of_run(i), rep_of_run[i]) << i;
    EXPECT_EQ(s.run_of_point(s.point_of_run(i), s.replication_of_run(i)), i) << i;
    EXPECT_EQ(s.run_spec(i).run, rep_of_run[i]) << i;  // common random numbers
  }
  const std::vector<std::string> arm_of{"a", "a", "a", "a", "b", "b", "c", "c", "c", "c", "c", "c"};
  for (std::size_t p = 0; p < s.points(); ++p) {
    ASSERT_NE(s.arm_of_point(p), nullptr);
    EXPECT_EQ(s.arm_of_point(p)->name, arm_of[p]) << p;
    EXPECT_EQ(s.replications_of_point(p), p < 4 ? 3u : p < 6 ? 2u : 1u) << p;
  }
  EXPECT_THROW((void)s.point_of_run(s.runs()), std::out_of_range);
  EXPECT_THROW((void)s.point(s.points()), std::out_of_range);
  EXPECT_EQ(s.run_of_point(6), 16u);
  EXPECT_EQ(s.run_of_point(5, 1), 15u);
  // Validation resolves one run of every point.
  validate_sweep(s, builtin_registry());
}

TEST(SweepArms, PointsHoldTheGridKeysThenTheArmsGridThenItsSet) {
  const SweepSpec s = parse_sweep(Json::parse(kArmsSweep), "arms.json", ".");
  EXPECT_EQ(s.point(0).dump(), R"({"lookahead_s":0.1,"lps":3,"quantum_s":0})");
  EXPECT_EQ(s.point(1).dump(), R"({"lookahead_s":0.1,"lps":7,"quantum_s":0})");
  EXPECT_EQ(s.point(2).dump(), R"({"lookahead_s":0.5,"lps":3,"quantum_s":0})");
  EXPECT_EQ(s.point(4).dump(), R"({"lookahead_s":0.1,"lps":3})");
  EXPECT_EQ(s.point(5).dump(), R"({"lookahead_s":0.5,"lps":3})");
  EXPECT_EQ(s.point(8).dump(), R"({"lookahead_s":0.1,"lps":3})");
  EXPECT_EQ(s.point(9).dump(), R"({"lookahead_s":0.5,"lps":1})");
  const ExperimentSpec r = s.run_spec(13);  // arm b, point 4, replication 1
  EXPECT_EQ(r.params["lps"], 3);
  EXPECT_EQ(r.params["lookahead_s"], 0.1);
  EXPECT_EQ(r.run, 1u);
  // The manifest holds the arms, with their replications resolved.
  const Json c = s.canonical();
  ASSERT_TRUE(c.contains("arms"));
  EXPECT_EQ(c["arms"][1].dump(), R"({"name":"b","set":{"lps":3},"grid":{},"replications":2})");
  EXPECT_EQ(c["arms"][2]["grid"].dump(), R"({"lps":[1,2,3]})");
  // Without arms the manifest has no "arms" key.
  EXPECT_FALSE(small_sweep().canonical().contains("arms"));
  // No top-level grid: the points are the arms' keys alone.
  const SweepSpec t = parse_sweep(Json::parse(R"({"base": {"kind": "phold"},
    "arms": [{"name": "x", "set": {"lps": 2}}, {"name": "y", "grid": {"lps": [4, 8]}}]})"),
                                  "t.json", ".");
  EXPECT_EQ(t.points(), 3u);
  EXPECT_EQ(t.runs(), 3u);
  EXPECT_EQ(t.point(0).dump(), R"({"lps":2})");
  EXPECT_EQ(t.point(2).dump(), R"({"lps":8})");
}

TEST(SweepArms, BadArmsNameTheKeyPath) {
  const auto with_arms = [](const std::string& arms, const std::string& extra = "") {
    std::string text = R"({"base": {"kind": "phold"}, "grid": {"lookahead_s": [0.1]}, )";
    text += extra;
    text += R"("arms": )";
    text += arms;
    text += "}";
    return sweep_error(text.c_str());
  };
  EXPECT_THAT(with_arms(R"([{"name": "a"}, {"name": "b", "set": {"lps": 3},
    "grid": {"lps": [1, 2]}}])"),
              HasSubstr("bad.json: key 'arms[1].set.lps': expected a key that is not also in "
                        "the arm's grid, got 3"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "set": {"lookahead_s": 0.2}}])"),
              HasSubstr("key 'arms[0].set.lookahead_s': expected a key that is not also in "
                        "the top-level grid"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "grid": {"lookahead_s": [0.2]}}])"),
              HasSubstr("key 'arms[0].grid.lookahead_s': expected a key that is not also in "
                        "the top-level grid"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "grid": {"mac.psi": [1]}, "set": {"mac": {}}}])"),
              HasSubstr("key 'arms[0].set.mac': expected a key that neither holds nor is "
                        "inside 'arms[0].grid.mac.psi'"));
  EXPECT_THAT(with_arms(R"([{"set": {"lps": 3}}])"),
              HasSubstr("key 'arms[0].name': expected a non-empty string, but it is missing"));
  EXPECT_THAT(with_arms(R"([{"name": ""}])"),
              HasSubstr("key 'arms[0].name': expected a non-empty string, got \"\""));
  EXPECT_THAT(with_arms(R"([{"name": "a"}, {"name": "a"}])"),
              HasSubstr("key 'arms[1].name': expected a name no other arm has (arms[0] has "
                        "it too)"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "replicatons": 2}])"),
              HasSubstr("unknown key 'arms[0].replicatons': did you mean 'replications'?"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "replications": 0}])"),
              HasSubstr("key 'arms[0].replications': expected an integer >= 1"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "grid": {"lps": []}}])"),
              HasSubstr("key 'arms[0].grid.lps': expected at least one value"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "set": [1]}])"),
              HasSubstr("key 'arms[0].set': expected an object"));
  EXPECT_THAT(with_arms("[]"), HasSubstr("key 'arms': expected a non-empty list of arms"));
  EXPECT_THAT(with_arms("[3]"), HasSubstr("key 'arms[0]': expected an object"));
  EXPECT_THAT(with_arms(R"([{"name": "a"}])",
                        R"("design": {"method": "lhs", "samples": 4},
                           "ranges": {"lps": {"lo": 1, "hi": 9}}, )"),
              HasSubstr("key 'design': expected no \"design\" in a sweep with \"arms\" (arms "
                        "crossed with a design are not supported)"));
  EXPECT_THAT(with_arms(R"([{"name": "a", "grid": {"lps": {"start": 1, "stop": 100000,
    "step": 1}}, "replications": 600}, {"name": "b", "grid": {"lps": {"start": 1,
    "stop": 100000, "step": 1}}, "replications": 600}])"),
              HasSubstr("key 'arms[1]': expected at most 1e8 runs in all"));
  // A bad key of an arm is found before running, named after the arm.
  const SweepSpec s = parse_sweep(Json::parse(R"({"base": {"kind": "phold"}, "arms": [{"name": "a"},
        {"name": "b", "set": {"lsp": 2}}]})"),
                                  "g.json", ".");
  try {
    validate_sweep(s, builtin_registry());
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("(arms[1].set lsp): unknown key 'lsp'"));
  }
}

std::vector<Json> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<Json> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(Json::parse(l));
  return lines;
}

TEST_F(Sweep, ArmsRunEndToEndWithTheArmBesideEachPoint) {
  const SweepSpec s = parse_sweep(Json::parse(kArmsSweep), "arms.json", ".");
  const SweepReport r = run(s, dir_, 2);
  EXPECT_EQ(r.runs, 22u);
  EXPECT_EQ(r.failed, 0u);
  const std::vector<Json> lines = read_lines(dir_ / "results.jsonl");
  ASSERT_EQ(lines.size(), 22u);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Json& j = lines[i];
    EXPECT_EQ(j["index"], i);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["point_index"], s.point_of_run(i));
    EXPECT_EQ(j["arm"], s.arm_of_point(s.point_of_run(i))->name);
    EXPECT_EQ(j["point"], s.point(s.point_of_run(i)));
    EXPECT_EQ(j["replication"], s.replication_of_run(i));
    EXPECT_EQ(j["run"], s.replication_of_run(i));
    EXPECT_EQ(j["config"]["lps"], j["point"]["lps"]);
  }
  // The same values and replication in two arms: the same random numbers, the same run.
  // Run 0 (arm a, lookahead 0.1, lps 3, quantum 0 = the base's) and run 12 (arm b).
  EXPECT_EQ(lines[0]["point"]["lps"], lines[12]["point"]["lps"]);
  EXPECT_EQ(lines[0]["metrics"]["fingerprint"], lines[12]["metrics"]["fingerprint"]);
  EXPECT_EQ(lines[1]["metrics"]["fingerprint"], lines[13]["metrics"]["fingerprint"]);

  const Json summary = Json::parse(slurp(dir_ / "summary.json"));
  EXPECT_EQ(summary["runs"], 22);
  EXPECT_EQ(summary["replications"], 2);
  EXPECT_EQ(summary["arms"], s.arms_json());
  ASSERT_EQ(summary["points"].size(), 12u);
  const Json& p4 = summary["points"][4];
  EXPECT_EQ(p4["point_index"], 4);
  EXPECT_EQ(p4["arm"], "b");
  EXPECT_EQ(p4["point"], Json::parse(R"({"lookahead_s": 0.1, "lps": 3})"));
  EXPECT_EQ(p4["runs"], 2);
  EXPECT_EQ(p4["metrics"]["events"]["n"], 2);
  EXPECT_EQ(summary["points"][0]["runs"], 3);
  EXPECT_EQ(summary["points"][11]["runs"], 1);
  EXPECT_EQ(summary["points"][11]["arm"], "c");

  // summary.csv: an arm column, the union of the points' keys, empty where one is absent.
  const std::string csv = slurp(dir_ / "summary.csv");
  EXPECT_THAT(csv, HasSubstr("point_index,arm,lookahead_s,lps,quantum_s,metric,n,mean"));
  EXPECT_THAT(csv, HasSubstr("\n0,a,0.1,3,0,events,3,"));
  EXPECT_THAT(csv, HasSubstr("\n4,b,0.1,3,,events,2,"));
  EXPECT_THAT(csv, HasSubstr("\n11,c,0.5,3,,events,1,"));
}

TEST_F(Sweep, AnArmsSweepResumesToTheUninterruptedResults) {
  const SweepSpec s = parse_sweep(Json::parse(kArmsSweep), "arms.json", ".");
  run(s, dir_ / "full", 2);
  const std::string full = without_timing_lines(dir_ / "full" / "results.jsonl");

  // Keep 14 complete lines (into arm b) and half of the 15th.
  run(s, dir_ / "crash", 1);
  const std::string text = slurp(dir_ / "crash" / "results.jsonl");
  std::size_t cut = 0;
  for (int k = 0; k < 14; ++k) cut = text.find('\n', cut) + 1;
  const std::size_t torn = cut + (text.find('\n', cut) - cut) / 2;
  fs::resize_file(dir_ / "crash" / "results.jsonl", torn);
  fs::remove(dir_ / "crash" / "summary.json");

  const SweepReport r = run(s, dir_ / "crash", 2, /*resume=*/true);
  EXPECT_EQ(r.resumed, 14u);
  EXPECT_EQ(without_timing_lines(dir_ / "crash" / "results.jsonl"), full);
  EXPECT_EQ(slurp(dir_ / "crash" / "summary.json"), slurp(dir_ / "full" / "summary.json"));
  EXPECT_EQ(slurp(dir_ / "crash" / "summary.csv"), slurp(dir_ / "full" / "summary.csv"));

  // An arm's replications changed: a different sweep.
  SweepSpec other = s;
  other.arms[1].replications = 3;
  try {
    SweepOutput(other, (dir_ / "full").string(), true);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("different sweep"));
  }
}

// --- overrides, grid sets, linked keys, replications by value ------------------------

SweepSpec parse_text(const char* text, const Registry* reg = nullptr,
                     const std::vector<Override>& cli = {}) {
  return parse_sweep(Json::parse(text), "x.json", ".", reg, cli);
}

std::string sweep_error_with(const char* text, const std::vector<Override>& cli) {
  try {
    parse_text(text, nullptr, cli);
  } catch (const ConfigError& e) {
    return std::string(e.what());
  }
  return std::string();
}

TEST(SweepOverrides, BaseOverridesThenSetApplyToEveryRunAndAreRecorded) {
  const char* text = R"({"base": {"kind": "ishigami"}, "grid": {"x1": [0.5, 1.0]},
    "base_overrides": {"a": 5, "b": 0.2}})";
  const SweepSpec s = parse_text(text, nullptr, {parse_override("a=3")});
  const Json r = resolve_experiment(s.run_spec(1), builtin_registry());
  EXPECT_EQ(r["a"].get<double>(), 3.0);  // --set wins over the file's base_overrides
  EXPECT_EQ(r["b"].get<double>(), 0.2);
  EXPECT_EQ(r["x1"].get<double>(), 1.0);
  EXPECT_EQ(s.canonical()["base_overrides"], Json::parse(R"({"b": 0.2, "a": 3})"));
  EXPECT_FALSE(
      parse_text(R"({"base": {"kind": "ishigami"}})").canonical().contains("base_overrides"));
  // An override of the seed is the sweep's seed.
  EXPECT_EQ(parse_text(R"({"base": {"kind": "ishigami"}, "seed": 4})", nullptr,
                       {parse_override("seed=9")})
                .seed,
            9u);
}

TEST(SweepOverrides, AKeyTheSweepVariesCannotBeOverridden) {
  const char* grid = R"({"base": {"kind": "ishigami"}, "grid": {"x1": [0.5, 1.0]}})";
  EXPECT_THAT(sweep_error_with(grid, {parse_override("x1=2")}),
              HasSubstr("x.json: --set x1: expected a key the sweep does not vary, but "
                        "'grid.x1' varies it"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "grid": {"x1": [0.5]},
    "base_overrides": {"x1": 2}})"),
              HasSubstr("key 'base_overrides.x1': expected a key the sweep does not vary "
                        "('grid.x1' does)"));
  EXPECT_THAT(sweep_error_with(kArmsSweep, {parse_override("quantum_s=1")}),
              HasSubstr("'arms[0].set.quantum_s' varies it"));
  EXPECT_THAT(sweep_error_with(R"({"base": {"kind": "mission"}, "grid": {"mac.psi": [1]}})",
                               {parse_override("mac={}")}),
              HasSubstr("--set mac: expected a key the sweep does not vary"));
  EXPECT_THAT(sweep_error_with(grid, {parse_override("run=2")}),
              HasSubstr("expected no \"run\" override"));
}

TEST(SweepGridSets, AGridValueGoesToTheNamedSetsOnly) {
  Registry reg;
  reg.add(std::make_unique<PerSet>());
  const SweepSpec s = parse_text(R"({"base": {"kind": "per_set", "rate": [9, 1, 1]},
    "grid": {"rate": {"values": [2, 3], "sets": [2, 3]}}})",
                                 &reg);
  EXPECT_EQ(s.point(1), Json::parse(R"({"rate": 3})"));  // the point keeps the scalar
  EXPECT_EQ(s.run_spec(1).params["rate"], Json::parse("[9, 3, 3]"));
  EXPECT_EQ(s.canonical()["grid"], Json::parse(R"({"rate": {"values": [2, 3], "sets": [2, 3]}})"));
  EXPECT_FALSE(s.canonical().contains("broadcasts"));
  // A plain scalar is a broadcast: every set takes it, validate warns, the manifest says so.
  const SweepSpec b =
      parse_text(R"({"base": {"kind": "per_set"}, "grid": {"rate": [2, 3]}})", &reg);
  EXPECT_EQ(b.run_spec(0).params["rate"], 2);
  EXPECT_EQ(b.canonical()["broadcasts"], Json::parse(R"({"grid.rate": 3})"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "per_set"},
    "grid": {"rate": {"values": [2], "sets": [4]}}})",
                          &reg),
              HasSubstr("key 'grid.rate.sets': expected set numbers from 1 to 3"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"},
    "grid": {"x1": {"values": [2], "sets": [1]}}})"),
              HasSubstr("key 'grid.x1.sets': expected a key that holds one value per"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "ishigami"}, "grid": {"x1": {"values": [2],
    "set": [1]}}})"),
              HasSubstr("unknown key 'grid.x1.set'"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "mission", "robots": 0},
    "grid": {"alliance.lambda_s": {"values": [150], "sets": [2]}}})"),
              HasSubstr("key 'grid.alliance.lambda_s.sets': expected a base that resolves"));
}

TEST(SweepLinked, ALinkedKeyFollowsTheValueOfItsSource) {
  const SweepSpec s = parse_text(R"({"base": {"kind": "phold", "end_time_s": 1},
    "grid": {"lps": [10, 256, 300]},
    "linked": {"events_per_lp": {"from": "lps", "when": [[">", 255, 2], ["==", 10, 5]],
                                 "else": 1}}})");
  EXPECT_EQ(s.point(0), Json::parse(R"({"lps": 10, "events_per_lp": 5})"));
  EXPECT_EQ(s.point(1)["events_per_lp"], 2);
  EXPECT_EQ(s.point(2)["events_per_lp"], 2);
  EXPECT_EQ(s.run_spec(1).params["events_per_lp"], 2);
  EXPECT_EQ(s.canonical()["linked"]["events_per_lp"]["from"], "lps");
  const SweepSpec e = parse_text(R"({"base": {"kind": "phold"}, "grid": {"lps": [3, 4]},
    "linked": {"events_per_lp": {"from": "lps", "when": [["==", 3, 7]], "else": 1}}})");
  EXPECT_EQ(e.point(1)["events_per_lp"], 1);
  // From an arm key present in every arm (its set or its grid).
  const SweepSpec a = parse_text(R"({"base": {"kind": "phold"}, "arms": [
    {"name": "x", "set": {"lps": 3}}, {"name": "y", "grid": {"lps": [300]}}],
    "linked": {"events_per_lp": {"from": "lps", "when": [[">=", 300, 2]], "else": 1}}})");
  EXPECT_EQ(a.point(0)["events_per_lp"], 1);
  EXPECT_EQ(a.point(1)["events_per_lp"], 2);
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "arms": [{"name": "x", "set":
    {"lps": 3}}, {"name": "y"}], "linked": {"events_per_lp": {"from": "lps", "when":
    [["==", 3, 2]], "else": 1}}})"),
              HasSubstr("key 'linked.events_per_lp.from': expected a key of the grid or the "
                        "ranges, or of every arm"));
  const auto bad = [](const char* linked) {
    std::string text = R"({"base": {"kind": "phold"}, "grid": {"lps": [3, 4], "quantum_s": [0]},
      "linked": )";
    text += linked;
    text += "}";
    return sweep_error(text.c_str());
  };
  EXPECT_THAT(bad(R"({"events_per_lp": {"from": "lsp", "when": [["==", 3, 1]], "else": 1}})"),
              HasSubstr("key 'linked.events_per_lp.from': expected a key of the grid"));
  EXPECT_THAT(bad(R"({"events_per_lp": {"from": "lps", "when": [["=", 3, 1]], "else": 1}})"),
              HasSubstr("key 'linked.events_per_lp.when[0]': expected [op, value, result]"));
  EXPECT_THAT(bad(R"({"events_per_lp": {"from": "lps", "when": [["<", "a", 1]], "else": 1}})"),
              HasSubstr("expected a number to compare with"));
  EXPECT_THAT(bad(R"({"events_per_lp": {"from": "lps", "when": [["==", 3, 1]]}})"),
              HasSubstr("key 'linked.events_per_lp.else': expected the value where no case"));
  EXPECT_THAT(bad(R"({"quantum_s": {"from": "lps", "when": [["==", 3, 1]], "else": 1}})"),
              HasSubstr("key 'linked.quantum_s': expected a key the sweep does not also vary"));
  EXPECT_THAT(bad(R"({"events_per_lp": {"from": "lps", "when": [], "else": 1}})"),
              HasSubstr("expected a non-empty list of cases"));
}

TEST(SweepReplicationsBy, PointsGetTheirOwnReplicationsInRunIndexOrder) {
  const SweepSpec s = parse_text(R"({"base": {"kind": "phold", "end_time_s": 1},
    "grid": {"lps": [3, 100, 1000], "quantum_s": [0, 1]}, "replications": 4,
    "replications_by": {"lps": {"100": 3, "1000": 2}}})");
  ASSERT_EQ(s.points(), 6u);
  EXPECT_EQ(s.runs(), 2u * 4 + 2 * 3 + 2 * 2);
  std::vector<std::size_t> reps;
  for (std::size_t p = 0; p < s.points(); ++p) reps.push_back(s.replications_of_point(p));
  EXPECT_EQ(reps, (std::vector<std::size_t>{4, 4, 3, 3, 2, 2}));
  for (std::size_t i = 0; i < s.runs(); ++i) {
    const std::size_t p = s.point_of_run(i), r = s.replication_of_run(i);
    EXPECT_EQ(s.run_of_point(p, r), i);
    EXPECT_EQ(s.run_spec(i).run, r);  // common random numbers: run index = replication
  }
  EXPECT_EQ(s.point_of_run(8), 2u);
  EXPECT_EQ(s.canonical()["replications_by"], Json::parse(R"({"lps": {"100": 3, "1000": 2}})"));
  // Within arms: the arm's own replications_by, then the sweep's, then the arm's count.
  const SweepSpec a = parse_text(R"({"base": {"kind": "phold", "end_time_s": 1},
    "replications_by": {"lps": {"7": 1}},
    "arms": [{"name": "a", "grid": {"lps": [3, 7]}, "replications": 3},
             {"name": "b", "grid": {"lps": [3, 7]}, "replications_by": {"lps": {"3": 2}}}]})");
  reps.clear();
  for (std::size_t p = 0; p < a.points(); ++p) reps.push_back(a.replications_of_point(p));
  EXPECT_EQ(reps, (std::vector<std::size_t>{3, 1, 2, 1}));
  EXPECT_EQ(a.runs(), 7u);
  EXPECT_EQ(a.arms_json()[1]["replications_by"], Json::parse(R"({"lps": {"3": 2}})"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "grid": {"lps": [3]},
    "replications_by": {"lsp": {"3": 1}}})"),
              HasSubstr("key 'replications_by.lsp': expected a key of the grid"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "grid": {"lps": [3]},
    "replications_by": {"lps": {"4": 1}}})"),
              HasSubstr("key 'replications_by.lps.4': expected a value that \"lps\" takes"));
  EXPECT_THAT(sweep_error(R"({"base": {"kind": "phold"}, "grid": {"lps": [3]},
    "replications_by": {"lps": {"3": 0}}})"),
              HasSubstr("key 'replications_by.lps.3': expected an integer >= 1"));
}

TEST_F(Sweep, ReplicationsByRunEndToEndIdenticallyForAnyJobs) {
  const SweepSpec s = parse_text(R"({"base": {"kind": "phold", "lps": 3, "end_time_s": 1},
    "grid": {"lps": [3, 5]}, "replications": 3, "replications_by": {"lps": {"5": 1}}})");
  run(s, dir_ / "one", 1);
  run(s, dir_ / "two", 2);
  EXPECT_EQ(without_timing_lines(dir_ / "one" / "results.jsonl"),
            without_timing_lines(dir_ / "two" / "results.jsonl"));
  std::ifstream in(dir_ / "one" / "results.jsonl");
  std::string line;
  std::vector<std::size_t> points;
  for (std::size_t i = 0; std::getline(in, line); ++i) {
    const Json j = Json::parse(line);
    EXPECT_EQ(j["index"], i);
    points.push_back(j["point_index"].get<std::size_t>());
  }
  EXPECT_EQ(points, (std::vector<std::size_t>{0, 0, 0, 1}));
  const Json summary = Json::parse(slurp(dir_ / "one" / "summary.json"));
  EXPECT_EQ(summary["points"][1]["runs"], 1);
  EXPECT_EQ(summary["replications_by"], Json::parse(R"({"lps": {"5": 1}})"));
}

// A kind whose metrics hold an id, a name and a number.
struct Leaders final : ExperimentKind {
  std::string name() const override { return "leaders"; }
  std::string summary() const override { return "elects a leader"; }
  std::vector<ParamInfo> params() const override { return {}; }
  std::vector<std::string> categorical_metrics() const override { return {"who.leader"}; }
  Json resolve(const Json& p, const ConfigSource&) const override {
    return Json{{"n", p.value("n", 3)}};
  }
  RunResult run(const Json& c, const RunContext& ctx) const override {
    RunResult r;
    r.metrics["who"]["leader"] = ctx.run % 2 == 0 ? Json(2) : Json(10);
    r.metrics["outcome"] = ctx.run == 2 ? Json() : Json(ctx.run < 2 ? "done" : "failed");
    r.metrics["time_s"] = c["n"].get<double>() + static_cast<double>(ctx.run);
    return r;
  }
};

TEST_F(Sweep, CategoricalMetricsAreCountedNotAveraged) {
  Registry reg;
  reg.add(std::make_unique<Leaders>());
  const SweepSpec s = parse_text(R"({"base": {"kind": "leaders"}, "replications": 5})", &reg);
  SweepOutput out(s, dir_.string(), false);
  Progress quiet(s.runs(), 0, false);
  run_sweep_local(s, reg, 2, out, quiet);
  const Json summary = summarize_sweep(s, (dir_ / "results.jsonl").string(), &reg);
  const Json& m = summary["points"][0]["metrics"];
  EXPECT_EQ(m["who.leader"], Json::parse(R"({"n": 5, "counts": {"2": 3, "10": 2}, "missing": 0})"));
  EXPECT_EQ(m["outcome"],
            Json::parse(R"({"n": 4, "counts": {"done": 2, "failed": 2}, "missing": 1})"));
  EXPECT_EQ(m["time_s"]["mean"].get<double>(), 5.0);
  const std::string csv = summary_csv(summary);
  EXPECT_THAT(csv, HasSubstr(",missing,counts\n"));
  EXPECT_THAT(csv, HasSubstr("0,who.leader,5,,,,,,,,,,,,0,\"{\"\"2\"\":3,\"\"10\"\":2}\"\n"));
  EXPECT_THAT(csv, HasSubstr("0,time_s,5,5.0,"));
}

}  // namespace
}  // namespace gremlins::sim
