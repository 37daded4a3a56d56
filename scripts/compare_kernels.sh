#!/usr/bin/env bash
# Compares our event kernel with ns-3 3.37's schedulers and a bare std::priority_queue
# loop on the same PHOLD benchmark (bench/compare), and prints events/s and the ratios
# as a markdown table.
#
# Every implementation runs at lps = 100, 1000, 10000, 100000, with quantum_s = 0 and
# with the tie-heavy quantum_s = 0.001, about 3 million events per run; the best of
# REPEATS runs counts. Exits non-zero if any implementation's event count or fingerprint
# differs from ours at the same point, i.e. if they did not all do the identical work.
#
# Usage: scripts/compare_kernels.sh
# Environment:
#   GREMLINS_BUILD  Release build directory, relative to the repo root (default: build);
#                   configured and built if missing (an existing binary is used as is).
#                   The two comparison programs are built into it.
#   REPEATS         runs per implementation and point (default: 3)
#   RUN_TIMEOUT     seconds after which an ns-3 run is abandoned, and that scheduler is not
#                   tried at larger lps in that variant (default: 30); a run that takes over
#                   a quarter of it is not repeated. Both keep the script under ~10 minutes.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
build=${GREMLINS_BUILD:-build}
start=$SECONDS

# Debian's ns3-core.pc names libgsl.so, which libns3-dev does not pull in.
ns3_ready() {
  pkg-config --exists ns3-core || return 1
  local f
  for f in $(pkg-config --libs ns3-core); do
    if [[ $f == /* && ! -e $f ]]; then return 1; fi
  done
}
if ! ns3_ready; then
  echo "installing libns3-dev ..." >&2
  apt-get update -q
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q libns3-dev libgsl-dev
fi

if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGREMLINS_TESTS=OFF \
    -DGREMLINS_BENCHMARKS=OFF
fi
if ! grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' "$build/CMakeCache.txt"; then
  echo "error: $build is not a Release build; set GREMLINS_BUILD to one" >&2
  exit 2
fi
if [[ ! -x $build/apps/gremlins ]]; then cmake --build "$build" --target gremlins -j2; fi
g++ -O3 -DNDEBUG -std=c++20 -I src bench/compare/heap_phold.cpp -o "$build/heap_phold"
# shellcheck disable=SC2046  # pkg-config output is meant to be word-split
g++ -O3 -DNDEBUG -std=c++20 -I src bench/compare/ns3_phold.cpp -o "$build/ns3_phold" \
  $(pkg-config --cflags --libs ns3-core)

status=0
BUILD=$build REPEATS=${REPEATS:-3} RUN_TIMEOUT=${RUN_TIMEOUT:-30} python3 - <<'EOF' || status=$?
import json, os, subprocess, sys, time

build = os.environ["BUILD"]
repeats = int(os.environ["REPEATS"])
timeout = float(os.environ["RUN_TIMEOUT"])
schedulers = ["Map", "Heap", "Calendar", "PriorityQueue", "List"]
impls = ["ours", "heap"] + schedulers
checked = ("events", "fingerprint", "min_lp_events", "max_lp_events")


def command(impl, lps, end, quantum):
    if impl == "ours":
        return [f"{build}/apps/gremlins", "run", "experiments/phold.json", "--set", f"lps={lps}",
                "--set", f"end_time_s={end!r}", "--set", f"quantum_s={quantum!r}"]
    if impl == "heap":
        return [f"{build}/heap_phold", str(lps), repr(end), repr(quantum)]
    return [f"{build}/ns3_phold", impl + "Scheduler", str(lps), repr(end), repr(quantum)]


def run(impl, lps, end, quantum):
    """One run's checked metrics, events/s and wall time, or None if an ns-3 run timed out."""
    t0 = time.monotonic()
    try:
        out = subprocess.run(command(impl, lps, end, quantum), capture_output=True, text=True,
                             check=True, timeout=timeout if impl in schedulers else None).stdout
    except subprocess.TimeoutExpired:
        return None
    wall = time.monotonic() - t0
    doc = json.loads(out)
    if impl == "ours":
        return {k: doc["metrics"][k] for k in checked}, doc["timing"]["events_per_s"], wall
    return {k: doc[k] for k in checked}, doc["events_per_s"], wall


header = (["lps", "quantum_s", "events", "ours", "bare heap"] + schedulers +
          ["ours / fastest ns-3", "ours / Map", "ours / bare heap"])
rows, mismatches, timeouts = [], [], []
for quantum in (0.0, 0.001):
    gave_up = set()  # timed out at a smaller lps; larger ones would take longer still
    for lps in (100, 1000, 10000, 100000):
        end = 3e6 * 1.1 / (lps * 16)
        active = [i for i in impls if (i != "List" or lps == 100) and i not in gave_up]
        best, work, done = {}, {}, set()
        for rep in range(repeats):
            for impl in active:
                if impl in done:
                    continue
                print(f"lps={lps} quantum_s={quantum} {impl} run {rep + 1}", file=sys.stderr)
                r = run(impl, lps, end, quantum)
                if r is None:
                    done.add(impl)
                    timeouts.append(f"{impl} at lps={lps} quantum_s={quantum:g}")
                    continue
                work[impl], rate, wall = r
                best[impl] = max(best.get(impl, 0.0), rate)
                if wall > timeout / 4:
                    done.add(impl)
        gave_up.update(i for i in active if i not in best)
        for impl, w in work.items():
            if w != work["ours"]:
                mismatches.append(f"{impl} at lps={lps} quantum_s={quantum:g}: {w} != ours "
                                  f"{work['ours']}")

        def cell(impl):
            if impl in best:
                return f"{best[impl] / 1e6:.2f}"
            return f"> {timeout:g} s" if impl in active else "-"

        def ratio(impl):
            return f"{best['ours'] / best[impl]:.2f}" if impl in best else "-"

        fastest = max((s for s in schedulers if s in best), key=best.get, default=None)
        rows.append([str(lps), f"{quantum:g}", str(work["ours"]["events"])] +
                    [cell(i) for i in impls] + [ratio(fastest), ratio("Map"), ratio("heap")])

print(f"PHOLD, about 3 million events per run, million events/s, best of {repeats}; runs over "
      f"{timeout / 4:g} s are not repeated; ns-3 runs over {timeout:g} s are abandoned and not "
      "tried at larger lps (-). Map..List are ns-3's schedulers; List only at lps=100 (O(n) "
      "insert).\n")
print("| " + " | ".join(header) + " |")
print("|" + "|".join("---:" for _ in header) + "|")
for row in rows:
    print("| " + " | ".join(row) + " |")
print()
for t in timeouts:
    print(f"timed out (not checked): {t}")
for m in mismatches:
    print(f"MISMATCH: {m}")
if mismatches:
    sys.exit(1)
print("all event counts and fingerprints match ours")
EOF
echo "took $((SECONDS - start)) s" >&2
exit "$status"
