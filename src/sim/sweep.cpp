#include "sim/sweep.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "des/run_budget.hpp"
#include "sim/atomic_file.hpp"
#include "sim/runner.hpp"
#include "sim/statistics.hpp"
#include "sim/sweep_analysis.hpp"

namespace gremlins::sim {

namespace fs = std::filesystem;

namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string dump_line(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The scalar leaves of a metrics object with dotted paths (arrays are not summarised).
void flatten_leaves(const Json& j, const std::string& prefix,
                    std::vector<std::pair<std::string, const Json*>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      flatten_leaves(it.value(), join_path(prefix, it.key()), out);
    }
  } else if (!j.is_array() && !prefix.empty()) {
    out.emplace_back(prefix, &j);
  }
}

// A categorical value as text: strings as they are, numbers in their shortest form.
std::string category(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return analysis::number_text(v.get<double>());
}

std::string csv_field(const Json& v) {
  if (v.is_null()) return "";
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void validate_sweep(const SweepSpec& spec, const Registry& registry) {
  for (std::size_t p = 0; p < spec.points(); ++p) {
    resolve_experiment(spec.run_spec(spec.run_of_point(p)), registry);
  }
}

RunLine execute_run(const SweepSpec& spec, std::size_t index, const Registry& registry,
                    unsigned threads) {
  const std::size_t point = spec.point_of_run(index);
  Json line = Json::object();
  line["index"] = index;
  line["point_index"] = point;
  if (const SweepArm* arm = spec.arm_of_point(point)) line["arm"] = arm->name;
  line["point"] = spec.point(point);
  line["replication"] = spec.replication_of_run(index);
  const ExperimentSpec run = spec.run_spec(index);
  bool failed = false;
  try {
    Json doc = run_experiment(run, registry, nullptr,
                              RunLimits{spec.max_events, spec.max_wall_s, threads});
    line["status"] = "ok";
    for (auto it = doc.begin(); it != doc.end(); ++it) line[it.key()] = std::move(it.value());
  } catch (const std::exception& e) {
    line["status"] = "failed";
    line["error"] = e.what();
    if (const auto* b = dynamic_cast<const des::BudgetExceeded*>(&e)) {
      line["stopped"] =
          b->reason() == des::BudgetExceeded::Reason::kEvents ? "max_events" : "max_wall_s";
    }
    line["experiment"] = run.name;
    line["kind"] = run.kind;
    line["seed"] = run.seed;
    line["run"] = run.run;
    failed = true;
  }
  return {dump_line(line), failed};
}

// ---------------------------------------------------------------------------------------

Progress::Progress(std::size_t total, std::size_t already_done, bool enabled,
                   double line_interval_s)
    : total_(total),
      start_done_(already_done),
      enabled_(enabled),
      tty_(::isatty(STDERR_FILENO) == 1),
      interval_s_(tty_ ? 0.2 : line_interval_s),
      started_(now_s()) {}

void Progress::update(std::size_t done, std::size_t failed) {
  if (enabled_ && now_s() - last_draw_ >= interval_s_) draw(done, failed, false);
}

void Progress::finish(std::size_t done, std::size_t failed) {
  if (enabled_) draw(done, failed, true);
}

void Progress::draw(std::size_t done, std::size_t failed, bool final) {
  const double t = now_s();
  last_draw_ = t;
  const double elapsed = t - started_;
  const double fresh = static_cast<double>(done - start_done_);
  const double rate = elapsed > 0 ? fresh / elapsed : 0;
  const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
  char text[160];
  std::snprintf(text, sizeof text, "%zu/%zu runs  %.1f runs/s  %s %.0f s  %zu failed", done, total_,
                rate, final ? "took" : "left", final ? elapsed : left, failed);
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done / total_) : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r[%s] %s\033[K%s", bar.c_str(), text, final ? "\n" : "");
  } else {
    std::fprintf(stderr, "sweep: %s\n", text);
  }
  std::fflush(stderr);
}

// ---------------------------------------------------------------------------------------

SweepOutput::SweepOutput(const SweepSpec& spec, const std::string& dir, bool resume)
    : spec_(spec), dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_ + ": cannot create folder: " + ec.message());
  const fs::path manifest = fs::path(dir_) / "sweep.json";
  const fs::path results = fs::path(dir_) / "results.jsonl";
  const std::string canonical = spec.canonical().dump(2) + "\n";
  if (fs::exists(results) && fs::file_size(results) > 0 && !resume) {
    throw ConfigError(results.string() +
                      ": exists; pass --resume to finish that sweep, or choose another --out");
  }
  if (resume && fs::exists(manifest)) {
    if (read_all(manifest) != canonical) {
      throw ConfigError(manifest.string() +
                        ": the folder holds a different sweep (base, grid, "
                        "replications or seed changed); cannot resume it");
    }
  } else {
    write_file_atomically(manifest.string(), canonical);
  }
  fd_ = ::open(results.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(results.string() + ": cannot open: " + std::strerror(errno));
  if (resume) {
    // Keep the complete lines that are runs 0, 1, 2, ... in order; cut off the rest.
    const std::string text = read_all(results);
    std::size_t keep = 0;
    for (std::size_t pos = 0; pos < text.size();) {
      const std::size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;
      const Json line = Json::parse(text.substr(pos, nl - pos), nullptr, false);
      if (line.is_discarded() || !line.contains("index") || line["index"] != next_) break;
      if (line.value("status", "") != "ok") ++failed_;
      ++next_;
      pos = keep = nl + 1;
    }
    if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0) {
      throw std::runtime_error(results.string() + ": cannot truncate: " + std::strerror(errno));
    }
  }
}

SweepOutput::~SweepOutput() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepOutput::write_line(const std::string& line) {
  std::string buf = line;
  buf += '\n';
  std::size_t done = 0;
  while (done < buf.size()) {
    const ssize_t n = ::write(fd_, buf.data() + done, buf.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw std::runtime_error(dir_ + "/results.jsonl: write failed: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

void SweepOutput::deliver(std::size_t index, RunLine line) {
  std::lock_guard lock(mutex_);
  pending_.emplace(index, std::move(line));
  for (auto it = pending_.begin(); it != pending_.end() && it->first == next_;
       it = pending_.erase(it)) {
    if (it->second.failed) ++failed_;
    write_line(it->second.text);
    ++next_;
  }
}

std::size_t SweepOutput::written() const {
  std::lock_guard lock(mutex_);
  return next_;
}

std::size_t SweepOutput::failed() const {
  std::lock_guard lock(mutex_);
  return failed_;
}

void SweepOutput::finish() {
  if (::fsync(fd_) != 0) throw std::runtime_error(dir_ + "/results.jsonl: fsync failed");
  const Json summary = summarize_sweep(spec_, (fs::path(dir_) / "results.jsonl").string());
  write_file_atomically((fs::path(dir_) / "summary.json").string(), summary.dump(2) + "\n");
  write_file_atomically((fs::path(dir_) / "summary.csv").string(), summary_csv(summary));
}

// ---------------------------------------------------------------------------------------

SweepReport run_sweep_local(const SweepSpec& spec, const Registry& registry, unsigned jobs,
                            SweepOutput& out, Progress& progress) {
  const double t0 = now_s();
  SweepReport report;
  report.runs = spec.runs();
  report.resumed = out.first_missing();
  std::atomic<std::size_t> next{out.first_missing()};
  std::mutex progress_mutex;
  const unsigned n = std::max(1u, jobs);
  // Each run's share of the machine (RunContext::threads).
  const unsigned share = std::max(1u, std::thread::hardware_concurrency() / n);
  auto worker = [&] {
    for (std::size_t i = next++; i < spec.runs(); i = next++) {
      out.deliver(i, execute_run(spec, i, registry, share));
      std::lock_guard lock(progress_mutex);
      progress.update(out.written(), out.failed());
    }
  };
  std::vector<std::thread> threads;
  for (unsigned k = 1; k < n; ++k) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  progress.finish(out.written(), out.failed());
  report.failed = out.failed();
  report.wall_s = now_s() - t0;
  return report;
}

// ---------------------------------------------------------------------------------------

namespace {

// Per point and metric: the numeric values (or, for a categorical metric, the counts per
// value) of the runs that have one; a run whose metric is null or absent (or that failed)
// counts as missing. Booleans count as 0/1.
struct PointData {
  std::size_t runs = 0, failed = 0;
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, analysis::Tally> counts;
};

// The summary of each metric of `order` at point `p`.
Json point_metrics(PointData& p, const std::vector<std::string>& order,
                   const std::set<std::string>& categorical) {
  Json metrics = Json::object();
  for (const auto& k : order) {
    if (p.runs == p.failed) break;  // nothing reported here
    if (categorical.count(k)) {
      Json counts = Json::object();
      std::size_t n = 0;
      for (const auto& [value, count] : p.counts[k]) {
        counts[value] = count;
        n += count;
      }
      metrics[k] = {{"n", n}, {"counts", std::move(counts)}, {"missing", p.runs - n}};
      continue;
    }
    std::vector<double>& v = p.values[k];
    Json m = to_json(summarize(v));
    if (v.empty()) {
      for (auto& [name, value] : m.items()) {
        if (name != "n") value = nullptr;
      }
    }
    m["missing"] = p.runs - v.size();
    metrics[k] = std::move(m);
  }
  return metrics;
}

}  // namespace

Json summarize_sweep(const SweepSpec& spec, const std::string& results_path,
                     const Registry* registry) {
  const Registry& reg = registry ? *registry : builtin_registry();
  std::map<std::string, std::vector<std::string>> declared;  // per kind
  std::set<std::string> categorical;
  std::vector<PointData> points(spec.points());
  std::vector<std::string> order;  // metric names in first-seen order
  std::map<std::string, bool> seen;
  std::ifstream in(results_path);
  std::string text;
  std::size_t total = 0, failed = 0;
  while (std::getline(in, text)) {
    const Json line = Json::parse(text);
    PointData& p = points.at(line.at("point_index").get<std::size_t>());
    ++p.runs;
    ++total;
    if (line.at("status") != "ok") {
      ++p.failed;
      ++failed;
      continue;
    }
    const std::string kind = line.value("kind", "");
    if (!declared.count(kind) && reg.find(kind))
      declared[kind] = reg.find(kind)->categorical_metrics();
    const auto& cat = declared[kind];
    std::vector<std::pair<std::string, const Json*>> flat;
    flatten_leaves(line.at("metrics"), "", flat);
    for (auto& [k, v] : flat) {
      if (seen.emplace(k, true).second) order.push_back(k);
      if (v->is_string() || std::find(cat.begin(), cat.end(), k) != cat.end())
        categorical.insert(k);
      if (v->is_null()) continue;
      if (categorical.count(k)) {
        ++p.counts[k][category(*v)];
      } else {
        p.values[k].push_back(v->is_boolean() ? (v->get<bool>() ? 1.0 : 0.0) : v->get<double>());
      }
    }
  }
  // A metric found categorical in a later run: its earlier numbers become counts too.
  for (auto& p : points) {
    for (const auto& k : categorical) {
      const auto it = p.values.find(k);
      if (it == p.values.end()) continue;
      for (const double v : it->second) ++p.counts[k][category(Json(v))];
      p.values.erase(it);
    }
  }
  Json out = Json::object();
  out["sweep"] = spec.name;
  out["runs"] = total;
  out["failed"] = failed;
  out["replications"] = spec.replications;
  out["seed"] = spec.seed;
  out["grid"] = spec.canonical()["grid"];
  if (!spec.arms.empty()) out["arms"] = spec.arms_json();
  spec.put_extras(out);
  if (spec.design) {
    const Json c = spec.canonical();
    out["design"] = c["design"];
    out["ranges"] = c["ranges"];
  }
  Json list = Json::array();
  for (std::size_t i = 0; i < points.size(); ++i) {
    Json metrics = point_metrics(points[i], order, categorical);
    Json entry = Json::object();
    entry["point_index"] = i;
    if (const SweepArm* arm = spec.arm_of_point(i)) entry["arm"] = arm->name;
    entry["point"] = spec.point(i);
    entry["runs"] = points[i].runs;
    entry["failed"] = points[i].failed;
    entry["metrics"] = std::move(metrics);
    list.push_back(std::move(entry));
  }
  out["points"] = std::move(list);

  // No indices of ids or names.
  std::vector<std::string> numeric;
  for (const auto& k : order) {
    if (!categorical.count(k)) numeric.push_back(k);
  }
  add_design_analysis(
      spec, numeric,
      [&points](std::size_t p, const std::string& k) {
        const auto it = points[p].values.find(k);
        return it == points[p].values.end() ? nullptr : &it->second;
      },
      out);
  return out;
}

std::string summary_csv(const Json& summary) {
  static const char* const kStats[] = {"n",   "mean", "sd",      "ci95_low", "ci95_high",
                                       "min", "p05",  "p25",     "p50",      "p75",
                                       "p95", "max",  "missing", "counts"};
  std::string out = "point_index";
  const auto field = [&out](const Json& v) {
    out += ',';
    out += csv_field(v);
  };
  // The point columns: every key of any point, in first-seen order (the grid keys, then
  // the ranged keys; with arms, each arm's keys after those of the arms before it). A
  // point without a key has an empty field there.
  const bool arms = summary.contains("arms");
  std::vector<std::string> keys;
  for (const auto& p : summary["points"]) {
    for (auto it = p["point"].begin(); it != p["point"].end(); ++it) {
      if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    }
  }
  if (arms) out += ",arm";
  for (const auto& k : keys) field(k);
  out += ",metric";
  for (const char* s : kStats) field(s);
  out += '\n';
  for (const auto& p : summary["points"]) {
    for (auto m = p["metrics"].begin(); m != p["metrics"].end(); ++m) {
      out += p["point_index"].dump();
      if (arms) field(p["arm"]);
      for (const auto& k : keys) field(p["point"].contains(k) ? p["point"][k] : Json());
      field(m.key());
      // A categorical metric has n, missing and counts (as JSON text), no statistics.
      for (const char* s : kStats) {
        const Json& v = m.value().contains(s) ? m.value()[s] : Json();
        field(v.is_object() ? Json(v.dump()) : v);
      }
      out += '\n';
    }
  }
  return out;
}

}  // namespace gremlins::sim
