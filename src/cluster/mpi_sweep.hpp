#pragma once
// Sweeps across MPI ranks (Boost.MPI; OpenMPI on Debian), with dynamic work distribution:
// rank 0 owns the output folder and hands out one run index at a time to whichever
// worker asks next, so slow runs never stall a fixed share; ranks 1..K-1 run them and
// send back their result lines. Rank 0 writes the lines in index order, so
// results.jsonl and summary.json are identical to a local sweep of the same file.
// Rank 0 only dispatches and writes (it runs no experiments); with a single rank the
// sweep runs locally on threads instead.

#include <string>

#include "sim/registry.hpp"
#include "sim/sweep.hpp"

namespace gremlins::cluster {

// True when this process was started by mpirun/srun (an MPI launcher's environment
// variables are set). Otherwise MPI is never initialised and the binary runs locally.
bool launched_by_mpi();

struct MpiSweepResult {
  bool is_root = false;  // only rank 0 has the report and wrote the folder
  sim::SweepReport report;
};

// Every rank calls this with the same spec. Throws on rank 0 for output problems.
MpiSweepResult run_sweep_mpi(const sim::SweepSpec& spec, const sim::Registry& registry,
                             const std::string& out_dir, bool resume, bool progress,
                             unsigned local_jobs);

}  // namespace gremlins::cluster
