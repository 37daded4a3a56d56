#include "help.hpp"

#include <algorithm>

namespace gremlins::app {

namespace {

const char* const kUsage =
    "usage: gremlins run [FILE] [--set dotted.key=value]... [--seed N] [--run R] [--out PATH]\n"
    "                    [--trace PATH]\n"
    "       gremlins sweep FILE [--set dotted.key=value]... [--jobs N] [--out DIR] [--resume]\n"
    "                    [--quiet]\n"
    "       gremlins validate FILE [--set dotted.key=value]...   (an experiment or a sweep)\n"
    "       gremlins resolve FILE [--set dotted.key=value]... [--seed N] [--run R]\n"
    "       gremlins describe [KIND] [--json]\n"
    "       gremlins replay TRACE -o PAGE.html [--budget-mb MB] [--pose-tolerance-m M]\n"
    "       gremlins help [COMMAND]   (or gremlins COMMAND --help)\n"
    "       gremlins --version\n";

struct CommandHelp {
  const char* name;
  const char* summary;  // one line, for the overview
  const char* text;     // the whole help text, after the summary
};

// One entry per command: synopsis, what it does, arguments and options (one line each),
// examples. Option lines are "  --name ARG   what it does".
const CommandHelp kCommands[] = {
    {"run", "run one experiment and print its result document (JSON)",
     "usage: gremlins run [FILE] [--set dotted.key=value]... [--seed N] [--run R] [--out PATH]\n"
     "                    [--trace PATH]\n"
     "\n"
     "Runs the experiment in FILE once and prints the result document (kind, config as it\n"
     "ran, metrics, timing) as JSON. Without FILE it runs the built-in default, the 3-robot\n"
     "mission (experiments/mission.json). Bad input is reported before anything runs.\n"
     "\n"
     "arguments:\n"
     "  FILE                    experiment document (JSON with a \"kind\"; see describe)\n"
     "options:\n"
     "  --set dotted.key=value  override a key before checking (repeatable); the value is\n"
     "                          JSON if it parses (3, 1e6, true, [1,2]), else plain text\n"
     "  --seed N                random seed (overrides the file's \"seed\", default 1)\n"
     "  --run R                 run (replication) index: an independent run of the same seed\n"
     "  --out PATH              write the result document to PATH instead of stdout\n"
     "  --trace PATH            also write the run's change points as JSON lines (docs/trace.md)\n"
     "  -h, --help              this text\n"
     "\n"
     "exit status: 0 done, 1 the run failed, 2 bad input or usage\n"
     "\n"
     "examples:\n"
     "  gremlins run experiments/election.json --set robots=10 --seed 3\n"
     "  gremlins run --set faults.kill_role=docking_leader --set faults.kill_at_s=45 "
     "--trace k.trace\n"},
    {"sweep", "run a sweep file: many runs over a grid or design, with summaries",
     "usage: gremlins sweep FILE [--set dotted.key=value]... [--jobs N] [--out DIR] [--resume]\n"
     "                    [--quiet]\n"
     "\n"
     "Runs every point and replication of the sweep file FILE (a \"base\" experiment and a\n"
     "\"grid\", \"design\" or \"arms\"; docs/sweeps.md), checking every point before the first\n"
     "run. Writes DIR/results.jsonl (one line per run, in run order), DIR/summary.json and\n"
     "DIR/summary.csv. Results do not depend on --jobs; started by mpirun, it spreads the\n"
     "runs over the MPI ranks.\n"
     "\n"
     "arguments:\n"
     "  FILE                    sweep document (JSON with a \"base\")\n"
     "options:\n"
     "  --set dotted.key=value  override a key of the base experiment for every run\n"
     "                          (repeatable)\n"
     "  --jobs N                worker threads (default: every hardware thread)\n"
     "  --out DIR               output folder (default: out/SWEEP_NAME); one that holds\n"
     "                          results already is refused unless --resume\n"
     "  --resume                finish an interrupted sweep in DIR (runs already there are kept)\n"
     "  --quiet                 no progress on stderr\n"
     "  -h, --help              this text\n"
     "\n"
     "exit status: 0 every run done, 1 a run failed (its row says why), 2 bad input or usage\n"
     "\n"
     "examples:\n"
     "  gremlins sweep experiments/sweep-phold.json --jobs 2 --out out/phold\n"
     "  gremlins sweep experiments/sweep-ishigami.json --set b=0.2 --out out/ishigami-b02\n"},
    {"validate", "check an experiment or sweep file without running it",
     "usage: gremlins validate FILE [--set dotted.key=value]...\n"
     "\n"
     "Checks FILE as `run` or `sweep` would (every key, type, range and cross-field rule;\n"
     "for a sweep, every point) and prints \"FILE: ok\" on stdout. Keys whose value the\n"
     "model replaces at run time are named as warnings on stderr. Nothing runs.\n"
     "\n"
     "arguments:\n"
     "  FILE                    experiment or sweep document (a sweep has \"base\", no \"kind\")\n"
     "options:\n"
     "  --set dotted.key=value  override a key before checking (repeatable; for a sweep, a\n"
     "                          key of its base experiment)\n"
     "  -h, --help              this text\n"
     "\n"
     "exit status: 0 valid, 2 bad input (the message names the file, the key and what was\n"
     "expected)\n"
     "\n"
     "examples:\n"
     "  gremlins validate experiments/mission.json --set robots=10\n"
     "  gremlins validate experiments/sweep-mission-delta-slow.json\n"},
    {"resolve", "print the resolved experiment (every default filled in) as JSON",
     "usage: gremlins resolve FILE [--set dotted.key=value]... [--seed N] [--run R]\n"
     "\n"
     "Prints the resolved experiment as JSON: one object {\"experiment\", \"kind\", \"seed\",\n"
     "\"run\", \"config\"} whose config holds every key with the value a run would use.\n"
     "Nothing runs; errors are reported as by validate.\n"
     "\n"
     "arguments:\n"
     "  FILE                    experiment document\n"
     "options:\n"
     "  --set dotted.key=value  override a key before resolving (repeatable)\n"
     "  --seed N                random seed (overrides the file's)\n"
     "  --run R                 run (replication) index\n"
     "  -h, --help              this text\n"
     "\n"
     "exit status: 0 resolved, 2 bad input or usage\n"
     "\n"
     "example:\n"
     "  gremlins resolve experiments/election.json --set robots=30\n"},
    {"describe", "list the experiment kinds, or one kind's parameters and metrics",
     "usage: gremlins describe [KIND] [--json]\n"
     "\n"
     "Without KIND, lists every experiment kind with a one-line summary. With KIND, lists\n"
     "its parameters, one `  key  (type, unit, default, range)` line each with its meaning\n"
     "below: the kind's own keys first, then each shared group (the PHY's, the MAC's, the\n"
     "world's, ...) under a heading of its own; then the metrics a run reports.\n"
     "\n"
     "arguments:\n"
     "  KIND                    an experiment kind (the \"kind\" of an experiment file)\n"
     "options:\n"
     "  --json                  print the same as JSON, for programs (docs/cli.md)\n"
     "  -h, --help              this text\n"
     "\n"
     "examples:\n"
     "  gremlins describe election\n"
     "  gremlins describe mission --json\n"},
    {"replay", "pack a trace into one self-contained HTML replay page",
     "usage: gremlins replay TRACE -o PAGE.html [--budget-mb MB] [--pose-tolerance-m M]\n"
     "\n"
     "Reads a trace written by `gremlins run --trace` and writes one HTML page that replays\n"
     "it in a browser (top view, side view of the climb, robot panels), with no outside\n"
     "files. Poses the robots' arcs predict are dropped, and above the budget the rest are\n"
     "thinned; stderr says how many.\n"
     "\n"
     "arguments:\n"
     "  TRACE                   trace file (JSON lines, docs/trace.md)\n"
     "options:\n"
     "  -o, --out PAGE.html     the page to write (required)\n"
     "  --budget-mb MB          size above which poses are thinned (default 18)\n"
     "  --pose-tolerance-m M    drop pose records the arc predicts this closely (default 0.001)\n"
     "  -h, --help              this text\n"
     "\n"
     "example:\n"
     "  gremlins run experiments/mission.json --trace m.trace --out m.json\n"
     "  gremlins replay m.trace -o m.html\n"},
    {"help", "print this overview, or one command's help",
     "usage: gremlins help [COMMAND]\n"
     "\n"
     "Without COMMAND, the overview of every command; with it, that command's help (the\n"
     "same as gremlins COMMAND --help).\n"
     "\n"
     "example:\n"
     "  gremlins help sweep\n"},
};

const CommandHelp* find(const std::string& name) {
  for (const auto& c : kCommands)
    if (name == c.name) return &c;
  return nullptr;
}

}  // namespace

const char* usage() {
  return kUsage;
}

bool asks_for_help(const std::vector<std::string>& args) {
  return std::any_of(args.begin(), args.end(),
                     [](const std::string& a) { return a == "--help" || a == "-h"; });
}

void print_overview(std::ostream& out) {
  out << "gremlins: a discrete-event simulator of small robots that elect a leader over an\n"
         "ASK radio (AR-TDMA MAC), coordinate with ALLIANCE, dock into a chain and climb\n"
         "stairs. One experiment file per run, sweep files for parameter studies.\n\n"
      << kUsage << "\ncommands:\n";
  for (const auto& c : kCommands) {
    std::string name = c.name;
    name.resize(10, ' ');
    out << "  " << name << c.summary << "\n";
  }
  out << "\nRun `gremlins help COMMAND` (or `gremlins COMMAND --help`) for a command's\n"
         "arguments, options and examples, and `gremlins describe KIND` for the keys of an\n"
         "experiment file.\n";
}

bool print_help(const std::string& command, std::ostream& out) {
  const CommandHelp* c = find(command);
  if (!c) return false;
  out << "gremlins " << c->name << ": " << c->summary << "\n\n" << c->text;
  return true;
}

std::vector<std::string> help_commands() {
  std::vector<std::string> out;
  for (const auto& c : kCommands) out.push_back(c.name);
  return out;
}

}  // namespace gremlins::app
