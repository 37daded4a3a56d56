// The `gremlins` command line: run, validate and describe experiments.
// Exit status: 0 success, 1 a run failed, 2 bad input or usage.

#include <algorithm>
#include <boost/program_options.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "default_experiment.hpp"
#include "describe.hpp"
#include "help.hpp"
#include "replay/replay_pack.hpp"
#include "replay/replay_page.hpp"
#include "sim/atomic_file.hpp"
#include "sim/build_info.hpp"
#include "sim/experiment_spec.hpp"
#include "sim/registry.hpp"
#include "sim/runner.hpp"
#include "sim/sweep.hpp"
#include "sim/sweep_spec.hpp"
#include "sim/trace.hpp"
#if GREMLINS_HAVE_MPI
#include "cluster/mpi_sweep.hpp"
#endif
#include <thread>

namespace po = boost::program_options;
using namespace gremlins;

namespace {

constexpr int kOk = 0;
constexpr int kRunFailed = 1;
constexpr int kBadInput = 2;

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Parsed {
  po::variables_map vm;
};

po::variables_map parse(const std::vector<std::string>& args, const po::options_description& opts,
                        const char* positional_name, int positional_max) {
  po::positional_options_description pos;
  if (positional_name) pos.add(positional_name, positional_max);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(args).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  return vm;
}

std::vector<sim::Override> set_overrides(const po::variables_map& vm) {
  std::vector<sim::Override> overrides;
  if (vm.count("set")) {
    for (const auto& s : vm["set"].as<std::vector<std::string>>()) {
      overrides.push_back(sim::parse_override(s));
    }
  }
  return overrides;
}

sim::ExperimentSpec load(const po::variables_map& vm) {
  const std::vector<sim::Override> overrides = set_overrides(vm);
  sim::ExperimentSpec spec = vm.count("file")
                                 ? sim::load_experiment(vm["file"].as<std::string>(), overrides)
                                 : sim::parse_experiment(app::default_experiment_text,
                                                         app::default_experiment_name, overrides);
  if (vm.count("seed")) spec.seed = vm["seed"].as<std::uint64_t>();
  if (vm.count("run")) spec.run = vm["run"].as<std::uint64_t>();
  return spec;
}

po::options_description experiment_options(bool with_output) {
  po::options_description opts("options");
  opts.add_options()("file", po::value<std::string>(), "experiment file")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "override a parameter: dotted.key=value (repeatable)");
  if (with_output) {
    opts.add_options()("seed", po::value<std::uint64_t>(), "seed (overrides the file's)")(
        "run", po::value<std::uint64_t>(), "run (replication) index")(
        "out", po::value<std::string>(), "write the result document here instead of stdout")(
        "trace", po::value<std::string>(), "write the run's change points here (JSON lines)");
  }
  return opts;
}

int cmd_run(const std::vector<std::string>& args) {
  const auto vm = parse(args, experiment_options(true), "file", 1);
  const sim::ExperimentSpec spec = load(vm);
  sim::Json doc;
  {
    const sim::ExperimentKind* kind = nullptr;
    sim::resolve_experiment(spec, sim::builtin_registry(), &kind);  // bad input before running
  }
  std::optional<sim::TraceWriter> trace;
  if (vm.count("trace")) trace.emplace(vm["trace"].as<std::string>());
  try {
    const sim::RunLimits limits{0, 0, std::max(1u, std::thread::hardware_concurrency())};
    doc =
        sim::run_experiment(spec, sim::builtin_registry(), trace ? &*trace : nullptr, limits, true);
  } catch (const sim::ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    std::cerr << "gremlins: run of " << spec.source.file() << " failed: " << e.what() << "\n";
    return kRunFailed;
  }
  const std::string text = doc.dump(2) + "\n";
  if (trace) trace->commit();
  if (vm.count("out")) {
    sim::write_file_atomically(vm["out"].as<std::string>(), text);
  } else {
    std::fwrite(text.data(), 1, text.size(), stdout);
  }
  return kOk;
}

int cmd_sweep(const std::vector<std::string>& args) {
  po::options_description opts("options");
  opts.add_options()("file", po::value<std::string>(), "sweep file")(
      "set", po::value<std::vector<std::string>>()->composing(),
      "override a key of the base experiment: dotted.key=value (repeatable)")(
      "jobs", po::value<unsigned>(), "worker threads (default: all cores)")(
      "out", po::value<std::string>(), "output folder (default: out/SWEEP_NAME)")(
      "resume", "finish an interrupted sweep in the output folder")("quiet",
                                                                    "no progress on stderr");
  const auto vm = parse(args, opts, "file", 1);
  if (!vm.count("file")) throw UsageError("sweep needs a FILE");
  const sim::SweepSpec spec =
      sim::load_sweep(vm["file"].as<std::string>(), nullptr, set_overrides(vm));
  sim::validate_sweep(spec, sim::builtin_registry());
  const std::string dir = vm.count("out") ? vm["out"].as<std::string>() : "out/" + spec.name;
  const unsigned jobs = vm.count("jobs") ? vm["jobs"].as<unsigned>()
                                         : std::max(1u, std::thread::hardware_concurrency());
  if (jobs == 0) throw UsageError("--jobs must be at least 1");
  const bool resume = vm.count("resume") > 0;
  const bool progress = vm.count("quiet") == 0;
  sim::SweepReport report;
#if GREMLINS_HAVE_MPI
  if (cluster::launched_by_mpi()) {
    const auto r =
        cluster::run_sweep_mpi(spec, sim::builtin_registry(), dir, resume, progress, jobs);
    if (!r.is_root) return kOk;
    report = r.report;
  } else
#endif
  {
    sim::SweepOutput out(spec, dir, resume);
    sim::Progress bar(spec.runs(), out.first_missing(), progress);
    report = sim::run_sweep_local(spec, sim::builtin_registry(), jobs, out, bar);
    out.finish();
  }
  std::fprintf(stderr, "sweep %s: %zu runs (%zu resumed, %zu failed) in %.2f s -> %s\n",
               spec.name.c_str(), report.runs, report.resumed, report.failed, report.wall_s,
               dir.c_str());
  return report.failed ? kRunFailed : kOk;
}

// True if the file is a sweep (it has a "base" and no "kind"); unreadable or malformed
// files are reported by the experiment loader, a key given twice by whichever loader
// reads the file (it does not change which keys are present).
bool is_sweep_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  try {
    const sim::Json doc = sim::Json::parse(in, nullptr, /*allow_exceptions=*/false);
    return doc.is_object() && doc.contains("base") && !doc.contains("kind");
  } catch (const sim::Json::exception&) {  // a number beyond double's range
    return false;
  }
}

int cmd_validate(const std::vector<std::string>& args) {
  const auto vm = parse(args, experiment_options(false), "file", 1);
  if (!vm.count("file")) throw UsageError("validate needs a FILE");
  const std::string file = vm["file"].as<std::string>();
  if (is_sweep_file(file)) {
    const sim::SweepSpec spec = sim::load_sweep(file, nullptr, set_overrides(vm));
    sim::validate_sweep(spec, sim::builtin_registry());
    std::cout << file << ": ok (sweep of " << spec.runs() << " runs";
    if (!spec.arms.empty())
      std::cout << ": " << spec.points() << " points in " << spec.arms.size() << " arms";
    std::cout << ")\n";
    const sim::Json broadcasts = spec.canonical().value("broadcasts", sim::Json::object());
    for (const auto& [key, sets] : broadcasts.items()) {
      std::cerr << file << ": warning: " << key
                << ": a scalar on a key with one value per behaviour set (" << sets.dump()
                << " sets): every set takes each value (give {\"values\", \"sets\"} to set "
                   "some only)\n";
    }
    return kOk;
  }
  const sim::ExperimentSpec spec = load(vm);
  sim::resolve_experiment(spec, sim::builtin_registry());
  std::cout << spec.source.file() << ": ok (kind \"" << spec.kind << "\")\n";
  for (const auto& w : sim::builtin_registry().find(spec.kind)->overridden(spec.params))
    std::cerr << spec.source.file() << ": warning: " << w << "\n";
  return kOk;
}

// The experiment as `run` would run it, without running it: one JSON object on stdout.
int cmd_resolve(const std::vector<std::string>& args) {
  const auto vm = parse(args, experiment_options(true), "file", 1);
  if (!vm.count("file")) throw UsageError("resolve needs a FILE");
  if (vm.count("out") || vm.count("trace")) throw UsageError("resolve takes no --out or --trace");
  const sim::ExperimentSpec spec = load(vm);
  sim::Json doc = sim::Json::object();
  doc["experiment"] = spec.name;
  doc["kind"] = spec.kind;
  doc["seed"] = spec.seed;
  doc["run"] = spec.run;
  doc["config"] = sim::resolve_experiment(spec, sim::builtin_registry());
  for (const auto& w : sim::builtin_registry().find(spec.kind)->overridden(spec.params))
    std::cerr << spec.source.file() << ": warning: " << w << "\n";
  std::cout << doc.dump(2) << "\n";
  return kOk;
}

int cmd_describe(const std::vector<std::string>& args) {
  po::options_description opts("options");
  opts.add_options()("kind", po::value<std::string>(), "experiment kind")(
      "json", "print JSON (docs/cli.md)");
  const auto vm = parse(args, opts, "kind", 1);
  const auto& reg = sim::builtin_registry();
  const bool json = vm.count("json") > 0;
  if (!vm.count("kind")) {
    app::describe_kinds(reg, json, std::cout);
    return kOk;
  }
  const std::string name = vm["kind"].as<std::string>();
  const sim::ExperimentKind* kind = reg.find(name);
  if (!kind) {
    std::string msg = "unknown experiment kind \"" + name + "\"";
    const std::string near = sim::nearest_key(name, reg.names());
    if (!near.empty()) msg += ": did you mean \"" + near + "\"?";
    throw UsageError(msg);
  }
  app::describe_kind(*kind, json, std::cout);
  return kOk;
}

// `gremlins help [COMMAND]`: the overview, or one command's help.
int cmd_help(const std::vector<std::string>& args) {
  if (args.empty()) {
    app::print_overview(std::cout);
    return kOk;
  }
  const std::string command = app::asks_for_help(args) ? "help" : args[0];
  if (args.size() > 1 && command != "help") throw UsageError("help takes at most one COMMAND");
  if (!app::print_help(command, std::cout)) throw UsageError("unknown command \"" + command + "\"");
  return kOk;
}

// Packs a trace into one self-contained HTML page (replay/replay_page.hpp).
int cmd_replay(const std::vector<std::string>& args) {
  po::options_description opts("options");
  replay::ReplayOptions ro;
  opts.add_options()("trace", po::value<std::string>(), "trace file (gremlins run --trace)")(
      "out,o", po::value<std::string>(), "the HTML page to write")(
      "budget-mb", po::value<double>(), "size above which poses are thinned (MB, default 18)")(
      "pose-tolerance-m", po::value<double>(),
      "pose records predicted this closely by the arc are dropped (m, default 0.001)");
  const auto vm = parse(args, opts, "trace", 1);
  if (!vm.count("trace")) throw UsageError("replay needs a TRACE");
  if (!vm.count("out")) throw UsageError("replay needs -o PAGE.html");
  if (vm.count("budget-mb")) {
    const double mb = vm["budget-mb"].as<double>();
    if (!(mb >= 0.01 && mb <= 1e5))
      throw UsageError("--budget-mb: expected a size in [0.01, 100000] MB");
    ro.budget_bytes = mb * 1e6;
  }
  if (vm.count("pose-tolerance-m")) {
    ro.pose_tolerance_m = vm["pose-tolerance-m"].as<double>();
    if (!(ro.pose_tolerance_m >= 0 && ro.pose_tolerance_m <= 1))
      throw UsageError("--pose-tolerance-m: expected a distance in [0, 1] m");
  }
  const std::string path = vm["trace"].as<std::string>();
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the trace");
  replay::ReplayStats st;
  const std::string page = replay::replay_html(replay::pack_trace(in, path, ro, &st));
  sim::write_file_atomically(vm["out"].as<std::string>(), page);
  std::fprintf(stderr,
               "replay: %zu events read, %zu packed (%zu poses dropped, poses thinned to %g m, "
               "battery and climb samples to %g s), %.2f MB -> %s\n",
               st.events_read, st.events_packed, st.poses_dropped, st.pose_thin_m,
               st.min_interval_s, static_cast<double>(page.size()) / 1e6,
               vm["out"].as<std::string>().c_str());
  return kOk;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cout << app::usage();
    return kBadInput;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    app::print_overview(std::cout);
    return kOk;
  }
  if (args[0] == "--version") {
    std::cout << "gremlins " << sim::build_info::version << " (" << sim::build_info::git_describe
              << ")\n";
    return kOk;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  // COMMAND --help (or -h) anywhere among its arguments: its help, whatever else is there.
  if (command != "help" && app::asks_for_help(args) && app::print_help(command, std::cout))
    return kOk;
  try {
    if (command == "help") return cmd_help(args);
    if (command == "run") return cmd_run(args);
    if (command == "sweep") return cmd_sweep(args);
    if (command == "validate") return cmd_validate(args);
    if (command == "resolve") return cmd_resolve(args);
    if (command == "describe") return cmd_describe(args);
    if (command == "replay") return cmd_replay(args);
    throw UsageError("unknown command \"" + command + "\"");
  } catch (const UsageError& e) {
    std::cerr << "gremlins: " << e.what() << "\n" << app::usage();
  } catch (const sim::ConfigError& e) {
    std::cerr << "gremlins: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "gremlins: " << e.what() << "\n";
  }
  return kBadInput;
}
