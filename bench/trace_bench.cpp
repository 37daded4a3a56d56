// Cost of tracing: formatting and writing one trace line with sim::TraceWriter, for the
// record shapes a mission writes most (pose at 2 Hz per moving robot, motivation change
// points). build/bench/trace_bench; the file goes to the system's temporary directory.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "sim/trace.hpp"

namespace {

using gremlins::sim::append_trace_number;
using gremlins::sim::TraceWriter;

std::string temp_trace() {
  return (std::filesystem::temp_directory_path() / "gremlins_trace_bench.trace").string();
}

void BM_PoseLine(benchmark::State& state) {
  TraceWriter w(temp_trace());
  w.header("bench", gremlins::sim::Json::object());
  std::string b;
  double t = 0;
  for (auto _ : state) {
    t += 0.5;
    b.assign("{\"t\":");
    append_trace_number(b, t);
    b += ",\"ev\":\"pose\",\"robot\":2,\"x\":";
    append_trace_number(b, 0.123456789 + t * 1e-6);
    b += ",\"y\":";
    append_trace_number(b, 1.3456789);
    b += ",\"theta\":";
    append_trace_number(b, -2.3456789);
    b += ",\"v\":0.08,\"omega\":0}";
    w.line(b);
  }
  state.SetItemsProcessed(state.iterations());
  w.commit();
  std::filesystem::remove(temp_trace());
}
BENCHMARK(BM_PoseLine);

void BM_NumberToString(benchmark::State& state) {
  double v = 0.1;
  for (auto _ : state) {
    v += 1e-7;
    benchmark::DoNotOptimize(gremlins::sim::trace_number(v));
  }
}
BENCHMARK(BM_NumberToString);

}  // namespace

BENCHMARK_MAIN();
