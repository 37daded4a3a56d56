// The MAC experiments' "series" and trace records (docs/trace.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "sim/sweep.hpp"
#include "sim/trace.hpp"

namespace gremlins::sim {
namespace {

namespace fs = std::filesystem;

Json run(const std::string& kind, std::vector<std::string> sets, TraceWriter* trace = nullptr) {
  std::vector<Override> o;
  for (const auto& s : sets) o.push_back(parse_override(s));
  const Json doc = {{"kind", kind}};
  return run_experiment(parse_experiment(doc.dump(), "test.json", o), builtin_registry(), trace);
}

// Every series: parallel arrays, non-decreasing times within the run, a unit.
void expect_shape(const Json& doc) {
  ASSERT_TRUE(doc.contains("series"));
  const double end = doc["metrics"].contains("simulated_s")
                         ? doc["metrics"]["simulated_s"].get<double>()
                         : doc["config"]["duration_s"].get<double>();
  for (const auto& [name, s] : doc["series"].items()) {
    ASSERT_TRUE(s["unit"].is_string()) << name;
    ASSERT_EQ(s["t_s"].size(), s["values"].size()) << name;
    ASSERT_GT(s["t_s"].size(), 0u) << name;
    for (std::size_t i = 1; i < s["t_s"].size(); ++i)
      EXPECT_LE(s["t_s"][i - 1].get<double>(), s["t_s"][i].get<double>()) << name;
    EXPECT_LE(s["t_s"].back().get<double>(), end + 1e-9) << name;
  }
}

TEST(MacSeries, ElectionSeriesEndAtTheMetrics) {
  const Json doc = run("election", {"robots=8"});
  expect_shape(doc);
  // "series" follows "metrics" in the document
  std::vector<std::string> keys;
  for (const auto& [k, v] : doc.items()) keys.push_back(k);
  const auto at = [&](const char* k) { return std::find(keys.begin(), keys.end(), k); };
  EXPECT_EQ(at("series"), at("metrics") + 1);
  const Json& s = doc["series"];
  ASSERT_TRUE(doc["metrics"]["formed"].get<bool>());
  EXPECT_EQ(s["members"]["values"].back(), doc["metrics"]["final_members"]);
  EXPECT_EQ(s["members"]["values"].back(), 7);
  EXPECT_EQ(s["members"]["values"].front(), 0);
  EXPECT_EQ(s["leader"]["values"].front(), nullptr);
  EXPECT_EQ(s["leader"]["unit"], "id");
  EXPECT_EQ(s["leaders_elected"]["values"].back(), doc["metrics"]["leaders_elected"]);
  EXPECT_EQ(s["frame_period_s"]["t_s"].size(), doc["metrics"]["frame_period_s"]["n"]);
  EXPECT_DOUBLE_EQ(s["members"]["t_s"].back().get<double>(),
                   doc["metrics"]["formation_time_s"].get<double>());
  // the same run again: the same series
  EXPECT_EQ(run("election", {"robots=8"})["series"].dump(), s.dump());
}

TEST(MacSeries, SeriesAreThinnedToTheCapKeepingEnds) {
  const Json full = run("frame", {"robots=3", "duration_s=120"});
  const Json cut = run("frame", {"robots=3", "duration_s=120", "series_max_points=10"});
  const Json& f = full["series"]["frame_period_s"];
  const Json& c = cut["series"]["frame_period_s"];
  ASSERT_GT(f["t_s"].size(), 10u);
  EXPECT_EQ(c["t_s"].size(), 10u);
  EXPECT_EQ(c["t_s"].front(), f["t_s"].front());
  EXPECT_EQ(c["t_s"].back(), f["t_s"].back());
  EXPECT_EQ(cut["metrics"].dump(), full["metrics"].dump());  // the cap changes no metric
  expect_shape(cut);
}

// The leader series keeps every change of leader however small the cap.
TEST(MacSeries, EveryChangeOfLeaderIsKept) {
  const std::vector<std::string> sets = {"robots=4", "victim=leader", "trials=6"};
  const Json full = run("failure-detection", sets);
  auto small = sets;
  small.push_back("series_max_points=2");
  const Json cut = run("failure-detection", small);
  const Json& l = full["series"]["leader"];
  EXPECT_GE(l["values"].size(), 2u * 6);  // no leader, then a new one, per trial
  EXPECT_EQ(cut["series"]["leader"].dump(), l.dump());
  EXPECT_LE(cut["series"]["members"]["t_s"].size(), 2u);
  std::size_t nulls = 0;
  for (const auto& v : l["values"]) nulls += v.is_null();
  EXPECT_GE(nulls, 6u);  // after each dead leader (and before the first frame)
}

TEST(MacSeries, ElectionTraceHasPowerJoinLeaderAndFrameRecords) {
  const auto path = fs::temp_directory_path() / "mac-series-election.trace";
  Json doc;
  {
    TraceWriter w(path.string());
    doc = run("election", {"robots=6"}, &w);
    w.commit();
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  const Json header = Json::parse(line);
  EXPECT_EQ(header["kind"], "election");
  EXPECT_EQ(header["robots"], 6);
  std::map<std::string, int> n;
  double t = 0;
  std::set<int> joined;
  while (std::getline(in, line)) {
    const Json e = Json::parse(line);
    EXPECT_GE(e["t"].get<double>(), t) << line;
    t = e["t"].get<double>();
    ++n[e["ev"].get<std::string>()];
    if (e["ev"] == "mac_join") joined.insert(e["robot"].get<int>());
    if (e["ev"] == "mac_frame") {
      EXPECT_TRUE(e.contains("last_period_s")) << line;
    }
  }
  EXPECT_EQ(n["power"], 6);
  EXPECT_EQ(joined.size(), 5u);
  EXPECT_GE(n["role"], 1);
  EXPECT_EQ(n["mac_frame"], doc["metrics"]["frames"].get<int>());
  fs::remove(path);
  // tracing changes nothing
  EXPECT_EQ(without_timing(run("election", {"robots=6"})).dump(), without_timing(doc).dump());
}

TEST(MacSeries, SweepRowsCarryTheSeriesVerbatim) {
  const fs::path dir = fs::temp_directory_path() / "mac-series-sweep";
  fs::remove_all(dir);
  const SweepSpec s =
      parse_sweep(Json::parse(R"({"sweep": "s", "base": {"kind": "election", "robots": 3},
                      "grid": {"robots": [3, 4]}})"),
                  "s.json", ".");
  {
    SweepOutput out(s, dir.string(), false);
    Progress quiet(s.runs(), out.first_missing(), false);
    run_sweep_local(s, builtin_registry(), 1, out, quiet);
    out.finish();
  }
  std::ifstream in(dir / "results.jsonl");
  std::string line;
  std::getline(in, line);
  const Json row = Json::parse(line);
  EXPECT_EQ(row["series"].dump(), run("election", {"robots=3"})["series"].dump());
  std::ifstream sum(dir / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(sum)), {});
  EXPECT_EQ(text.find("frame_period_s.t_s"), std::string::npos);
  EXPECT_EQ(text.find("\"series\""), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gremlins::sim
