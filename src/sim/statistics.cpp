#include "sim/statistics.hpp"

namespace gremlins::sim {

Json to_json(const Summary& s) {
  Json j = Json::object();
  j["n"] = s.n;
  j["mean"] = s.mean;
  j["sd"] = s.sd;
  j["ci95_low"] = s.n > 1 ? Json(s.ci95_low) : Json();
  j["ci95_high"] = s.n > 1 ? Json(s.ci95_high) : Json();
  j["min"] = s.min;
  j["p05"] = s.p05;
  j["p25"] = s.p25;
  j["p50"] = s.p50;
  j["p75"] = s.p75;
  j["p95"] = s.p95;
  j["max"] = s.max;
  return j;
}

Json distribution_json(std::span<double> values) {
  const Summary s = summarize(values);
  return Json{{"mean", s.mean}, {"p50", s.p50}, {"p95", s.p95}, {"max", s.max}, {"n", s.n}};
}

}  // namespace gremlins::sim
