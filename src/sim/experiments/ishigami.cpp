#include "sim/experiments/ishigami.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "des/random_streams.hpp"

namespace gremlins::sim {

namespace {

class IshigamiExperiment final : public TypedExperiment<IshigamiConfig> {
 public:
  std::string name() const override { return "ishigami"; }
  std::string summary() const override {
    return "Ishigami-Homma test function with known Sobol indices (tests sweep designs)";
  }

 protected:
  const Schema<IshigamiConfig>& schema() const override {
    static const Schema<IshigamiConfig> s = [] {
      Schema<IshigamiConfig> s;
      const Bounds finite = Bounds::between(-1e6, 1e6);
      s.number("x1", &IshigamiConfig::x1, 0.0, finite, "1",
               "first input (the known indices assume uniform on [-pi, pi])");
      s.number("x2", &IshigamiConfig::x2, 0.0, finite, "1", "second input");
      s.number("x3", &IshigamiConfig::x3, 0.0, finite, "1", "third input");
      s.number("a", &IshigamiConfig::a, 7.0, finite, "1",
               "weight of sin^2(x2); 7 is the usual choice (Ishigami and Homma 1990)");
      s.number("b", &IshigamiConfig::b, 0.1, finite, "1",
               "weight of x3^4 sin(x1); 0.1 is the usual choice");
      s.number("noise_sd", &IshigamiConfig::noise_sd, 0.0, Bounds::between(0, 1e6), "1",
               "standard deviation of additive Gaussian noise from the stream "
               "ishigami/noise/<x1>,<x2>,<x3> (independent between points; 0 = none)");
      return s;
    }();
    return s;
  }

  RunResult run_typed(const IshigamiConfig& cfg, const RunContext& ctx) const override {
    RunResult r;
    r.metrics["y"] =
        cfg.noise_sd > 0 ? ishigami(cfg) + ishigami_noise(cfg, ctx.seed, ctx.run) : ishigami(cfg);
    return r;
  }
};

}  // namespace

double ishigami(const IshigamiConfig& c) {
  const double s2 = std::sin(c.x2);
  return std::sin(c.x1) + c.a * s2 * s2 + c.b * std::pow(c.x3, 4) * std::sin(c.x1);
}

double ishigami_noise(const IshigamiConfig& c, std::uint64_t seed, std::uint64_t run) {
  std::string name = "ishigami/noise/";
  for (const double x : {c.x1, c.x2, c.x3}) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx,",
                  static_cast<unsigned long long>(std::bit_cast<std::uint64_t>(x)));
    name += buf;
  }
  name.pop_back();
  auto rng = des::RandomStreams(seed, run).stream(name);
  // Box-Muller: u1 in (0, 1] keeps the logarithm finite.
  const double u1 = (static_cast<double>(rng() >> 11) + 1) * 0x1p-53;
  const double u2 = static_cast<double>(rng() >> 11) * 0x1p-53;
  return c.noise_sd * std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

std::unique_ptr<ExperimentKind> make_ishigami_experiment() {
  return std::make_unique<IshigamiExperiment>();
}

}  // namespace gremlins::sim
