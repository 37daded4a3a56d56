#include "sim/experiments/ishigami.hpp"

#include <cmath>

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
      return s;
    }();
    return s;
  }

  RunResult run_typed(const IshigamiConfig& cfg, const RunContext&) const override {
    RunResult r;
    r.metrics["y"] = ishigami(cfg);
    return r;
  }
};

}  // namespace

double ishigami(const IshigamiConfig& c) {
  const double s2 = std::sin(c.x2);
  return std::sin(c.x1) + c.a * s2 * s2 + c.b * std::pow(c.x3, 4) * std::sin(c.x1);
}

std::unique_ptr<ExperimentKind> make_ishigami_experiment() {
  return std::make_unique<IshigamiExperiment>();
}

}  // namespace gremlins::sim
