// Sweeps with a Morris design ("screening") and Sobol' sweeps with replications of a noisy
// model (the noise share beside the indices).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sim/registry.hpp"
#include "sim/sensitivity.hpp"
#include "sim/sweep.hpp"

namespace gremlins::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    parse_sweep(Json::parse(text), "bad.json", ".");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* const kPi = "3.141592653589793";

// An Ishigami sweep: `design` and `analysis` spliced into the document.
std::string ishigami_sweep(const std::string& design, const std::string& analysis,
                           const std::string& extra = "") {
  std::string r = "{\"lo\": -";
  r += kPi;
  r += ", \"hi\": ";
  r += kPi;
  r += "}";
  std::string doc = "{\"base\": {\"kind\": \"ishigami\"" + extra + "}, \"seed\": 3, ";
  doc += "\"design\": " + design + ", \"ranges\": {\"x1\": " + r + ", \"x2\": " + r;
  doc += ", \"x3\": " + r + "}";
  if (!analysis.empty()) doc += ", \"analysis\": " + analysis;
  return doc + "}";
}

class SweepRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gremlins_screening_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Json run(const SweepSpec& s, const std::string& sub, unsigned jobs) {
    SweepOutput out(s, (dir_ / sub).string(), false);
    Progress quiet(s.runs(), 0, false);
    run_sweep_local(s, builtin_registry(), jobs, out, quiet);
    out.finish();
    std::ifstream in(dir_ / sub / "summary.json");
    std::stringstream text;
    text << in.rdbuf();
    return Json::parse(text.str());
  }
  fs::path dir_;
};

TEST(SweepMorris, TrajectoriesAreTheDesignRowsAndTheManifestNamesThem) {
  const SweepSpec s = parse_sweep(
      Json::parse(ishigami_sweep(R"({"method": "morris", "trajectories": 5, "levels": 6})",
                                 R"({"screening": true, "bootstrap": 10})")),
      "m.json", ".");
  EXPECT_EQ(s.design_rows(), 5u * 4u);
  EXPECT_EQ(s.runs(), 20u);
  // Consecutive points of a trajectory differ in one key, by Delta = 0.6 of the range.
  for (std::size_t j = 1; j < 4; ++j) {
    const Json a = s.point(j - 1), b = s.point(j);
    int changed = 0;
    for (const char* k : {"x1", "x2", "x3"}) {
      if (a[k] != b[k]) {
        ++changed;
        EXPECT_NEAR(std::abs(b[k].get<double>() - a[k].get<double>()), 0.6 * 2 * M_PI, 1e-9);
      }
    }
    EXPECT_EQ(changed, 1);
  }
  const Json c = s.canonical();
  EXPECT_EQ(c["design"], Json::parse(R"({"method": "morris", "trajectories": 5, "levels": 6})"));
  EXPECT_EQ(c["analysis"], Json::parse(R"({"screening": true, "bootstrap": 10})"));
}

TEST(SweepMorris, BadMorrisDesignsNameTheKey) {
  EXPECT_THAT(error_of(ishigami_sweep(R"({"method": "morris"})", "")),
              HasSubstr("key 'design.trajectories': expected an integer from 2 to 100000"));
  EXPECT_THAT(error_of(ishigami_sweep(R"({"method": "morris", "trajectories": 1})", "")),
              HasSubstr("key 'design.trajectories': expected an integer from 2"));
  EXPECT_THAT(
      error_of(ishigami_sweep(R"({"method": "morris", "trajectories": 10, "levels": 5})", "")),
      HasSubstr(
          "key 'design.levels': expected an even integer from 2 to 1000 (4 is usual), got 5"));
  EXPECT_THAT(
      error_of(ishigami_sweep(R"({"method": "morris", "trajectories": 10, "samples": 8})", "")),
      HasSubstr("key 'design.samples': expected no \"samples\" in a Morris design"));
  EXPECT_THAT(
      error_of(ishigami_sweep(R"({"method": "sobol", "samples": 8, "trajectories": 10})", "")),
      HasSubstr("key 'design.trajectories': expected no \"trajectories\" unless design.method "
                "is \"morris\""));
  EXPECT_THAT(
      error_of(ishigami_sweep(R"({"method": "sobol", "samples": 8})", R"({"screening": true})")),
      HasSubstr("key 'analysis.screening': expected a sweep with a \"design\" of method "
                "\"morris\""));
  EXPECT_THAT(error_of(ishigami_sweep(R"({"method": "morris", "trajectories": 10})",
                                      R"({"sensitivity": true})")),
              HasSubstr("key 'analysis.sensitivity': expected design.method \"sobol\""));
  EXPECT_EQ(error_of(ishigami_sweep(R"({"method": "morris", "trajectories": 100000})", "")),
            "");  // at the bound: accepted (400000 points)
  EXPECT_THAT(error_of(ishigami_sweep(R"({"method": "morrs", "trajectories": 10})", "")),
              HasSubstr("did you mean \"morris\"?"));
}

TEST_F(SweepRun, MorrisScreeningOfIshigamiRanksX3AsAnInteractionForAnyJobs) {
  const SweepSpec s =
      parse_sweep(Json::parse(ishigami_sweep(R"({"method": "morris", "trajectories": 200})",
                                             R"({"screening": true, "bootstrap": 100})")),
                  "m.json", ".");
  const Json one = run(s, "one", 1), two = run(s, "two", 2);
  EXPECT_EQ(one, two);
  const Json& y = one["screening"]["y"];
  // Exact values under the p = 4 design (morris_test.cpp): mu* 7.70, 7.88, 6.25;
  // sigma 6.25, 7.88, 8.84.
  EXPECT_NEAR(y["x1"]["mu_star"].get<double>(), 7.70, 0.9);
  EXPECT_EQ(y["x2"]["mu_star"].get<double>(), 7.875);  // every x2 effect is +-7.875
  EXPECT_NEAR(y["x3"]["sigma"].get<double>(), 8.84, 0.9);
  EXPECT_GT(y["x3"]["sigma"].get<double>(), y["x3"]["mu_star"].get<double>());
  EXPECT_LE(y["x3"]["mu_star_ci95"][0].get<double>(), y["x3"]["mu_star"].get<double>());
  EXPECT_EQ(one["screening_method"]["levels"], 4);
  EXPECT_FALSE(one.contains("sensitivity"));
  EXPECT_FALSE(one.contains("screening_noise"));  // one replication
}

TEST(SweepMorris, LogIntegerAndChoiceRangesMapTheLevels) {
  // p = 4 levels at u = 0, 1/3, 2/3, 1: a log range from 1 to 1000 takes 1, 10, 100, 1000;
  // an integer key rounds lo + u (hi - lo); two choices are picked by floor(u n) (levels 0
  // and 1/3 the first, 2/3 and 1 the second), so every step of Delta = 2/3 changes choice.
  const SweepSpec s = parse_sweep(Json::parse(R"({"base": {"kind": "phold", "end_time_s": 1},
    "design": {"method": "morris", "trajectories": 30},
    "ranges": {"lookahead_s": {"lo": 1, "hi": 1000, "log": true}, "lps": {"lo": 1, "hi": 10},
               "quantum_s": [0, 0.01]}})"),
                                  "m.json", ".");
  std::set<double> lookahead;
  std::set<std::int64_t> lps;
  for (std::size_t p = 0; p < s.points(); ++p) {
    const Json pt = s.point(p);
    lookahead.insert(std::round(pt["lookahead_s"].get<double>() * 1e6) / 1e6);
    lps.insert(pt["lps"].get<std::int64_t>());
    if (p % 4 != 0 && pt["quantum_s"] == s.point(p - 1)["quantum_s"]) {
      EXPECT_TRUE(pt["lps"] != s.point(p - 1)["lps"] ||
                  pt["lookahead_s"] != s.point(p - 1)["lookahead_s"]);
    }
  }
  EXPECT_EQ(lookahead, (std::set<double>{1, 10, 100, 1000}));
  EXPECT_EQ(lps, (std::set<std::int64_t>{1, 4, 7, 10}));
}

// y = Ishigami + N(0, 3^2) noise independent between points; Var f = 13.84, so a single
// run's variance is 22.84 and the noise's share of it 9 / 22.84 = 0.39. The indices on the
// means of 4 replications (noise variance 9/4 in the means) are much closer to the analytic
// ones than the indices of one replication (noise variance 9).
TEST_F(SweepRun, SobolOnReplicationMeansSeparatesTheNoiseAndReportsItsShare) {
  const std::string design = R"({"method": "sobol", "samples": 256})";
  const SweepSpec s =
      parse_sweep(Json::parse(ishigami_sweep(design, R"({"sensitivity": true, "bootstrap": 0})",
                                             ", \"noise_sd\": 3")
                                  .insert(1, "\"replications\": 4, ")),
                  "n.json", ".");
  const Json summary = run(s, "noisy", 2);
  const double first[] = {0.3139, 0.4424, 0.0}, total[] = {0.5576, 0.4424, 0.2437};
  const Json& mean_block = summary["sensitivity"]["y"];
  // The same analysis on replication 0 alone: y per design row from results.jsonl.
  std::vector<double> y0(s.design_rows());
  std::ifstream in(dir_ / "noisy" / "results.jsonl");
  for (std::string line; std::getline(in, line);) {
    const Json j = Json::parse(line);
    if (j["replication"] == 0) y0[j["point_index"].get<std::size_t>()] = j["metrics"]["y"];
  }
  const SobolEstimate single = sobol_indices(y0, 3);
  double err_means = 0, err_single = 0;
  const char* keys[] = {"x1", "x2", "x3"};
  for (std::size_t i = 0; i < 3; ++i) {
    err_means += std::abs(mean_block[keys[i]]["first"].get<double>() - first[i]) +
                 std::abs(mean_block[keys[i]]["total"].get<double>() - total[i]);
    err_single += std::abs(single.first[i] - first[i]) + std::abs(single.total[i] - total[i]);
  }
  EXPECT_LT(err_means, 0.5 * err_single) << err_means << " vs " << err_single;
  EXPECT_GT(err_single, 0.5);  // the noise biases every index of a single replication
  const Json& noise = summary["sensitivity_noise"]["y"];
  EXPECT_NEAR(noise["within_variance"].get<double>(), 9.0, 1.0);
  EXPECT_NEAR(noise["share"].get<double>(), 9.0 / 22.84, 0.05);
  EXPECT_NEAR(noise["share_of_means"].get<double>(), 2.25 / 16.09, 0.04);

  // Without noise the replications are identical: a noise share of exactly 0.
  const SweepSpec quiet =
      parse_sweep(Json::parse(ishigami_sweep(R"({"method": "sobol", "samples": 16})",
                                             R"({"sensitivity": true, "bootstrap": 0})")
                                  .insert(1, "\"replications\": 2, ")),
                  "q.json", ".");
  EXPECT_EQ(run(quiet, "quiet", 1)["sensitivity_noise"]["y"]["share"].get<double>(), 0.0);
}

}  // namespace
}  // namespace gremlins::sim
