#include "cluster/mpi_sweep.hpp"

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#include <boost/serialization/string.hpp>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <thread>

namespace gremlins::cluster {

namespace mpi = boost::mpi;

namespace {

enum Tag : int { kReady = 1, kResult = 2, kWork = 3, kStop = 4 };

// A result line travels as "<index> <failed 0|1> <text>".
std::string pack(std::size_t index, const sim::RunLine& line) {
  return std::to_string(index) + (line.failed ? " 1 " : " 0 ") + line.text;
}

std::pair<std::size_t, sim::RunLine> unpack(const std::string& msg) {
  const std::size_t sp = msg.find(' ');
  sim::RunLine line{msg.substr(sp + 3), msg[sp + 1] == '1'};
  return {std::stoull(msg.substr(0, sp)), std::move(line)};
}

}  // namespace

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v)) return true;
  }
  return false;
}

MpiSweepResult run_sweep_mpi(const sim::SweepSpec& spec, const sim::Registry& registry,
                             const std::string& out_dir, bool resume, bool progress,
                             unsigned local_jobs) {
  static mpi::environment env(mpi::threading::single);
  mpi::communicator world;
  MpiSweepResult result;
  result.is_root = world.rank() == 0;

  if (world.size() == 1) {
    sim::SweepOutput out(spec, out_dir, resume);
    sim::Progress bar(spec.runs(), out.first_missing(), progress);
    result.report = sim::run_sweep_local(spec, registry, local_jobs, out, bar);
    out.finish();
    return result;
  }

  if (world.rank() != 0) {
    world.send(0, kReady, std::string());
    for (;;) {
      std::size_t index = 0;
      const mpi::status st = world.recv(0, mpi::any_tag, index);
      if (st.tag() == kStop) break;
      world.send(0, kResult, pack(index, sim::execute_run(spec, index, registry)));
    }
    return result;
  }

  // Rank 0: if the folder cannot be opened, the workers must still be told to stop.
  std::unique_ptr<sim::SweepOutput> out;
  std::optional<std::string> error;
  try {
    out = std::make_unique<sim::SweepOutput>(spec, out_dir, resume);
  } catch (const std::exception& e) {
    error = e.what();
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t next = out ? out->first_missing() : spec.runs();
  const std::size_t resumed = next;
  sim::Progress bar(spec.runs(), next, progress && out);
  int active = world.size() - 1;
  while (active > 0) {
    // Poll instead of a blocking receive: OpenMPI's blocking receive spins, and rank 0
    // would take a core from the workers on the same node. Polling every <= 1 ms costs
    // at most that much latency per run.
    boost::optional<mpi::status> probe;
    for (auto nap = std::chrono::microseconds(20);
         !(probe = world.iprobe(mpi::any_source, mpi::any_tag));
         nap = std::min(nap * 2, std::chrono::microseconds(1000))) {
      std::this_thread::sleep_for(nap);
    }
    std::string msg;
    const mpi::status st = world.recv(probe->source(), probe->tag(), msg);
    if (st.tag() == kResult && out) {
      auto [index, line] = unpack(msg);
      out->deliver(index, std::move(line));
      bar.update(out->written(), out->failed());
    }
    if (next < spec.runs()) {
      world.send(st.source(), kWork, next++);
    } else {
      world.send(st.source(), kStop, std::size_t{0});
      --active;
    }
  }
  if (error) throw sim::ConfigError(*error);
  bar.finish(out->written(), out->failed());
  out->finish();
  result.report.runs = spec.runs();
  result.report.resumed = resumed;
  result.report.failed = out->failed();
  result.report.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace gremlins::cluster
