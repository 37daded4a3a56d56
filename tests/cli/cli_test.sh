#!/usr/bin/env bash
# Whole-program tests of the gremlins command line: usage, result documents,
# reproducibility and bad-input handling. Usage: cli_test.sh GREMLINS_BINARY SOURCE_DIR
set -u
bin=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_fail NAME EXPECTED_SUBSTRING ARGS... : exit status 2 and the message on stderr.
expect_fail() {
  local name=$1 want=$2
  shift 2
  "$bin" "$@" >"$work/stdout" 2>"$work/stderr"
  local rc=$?
  if [ "$rc" -ne 2 ]; then bad "$name: exit $rc, expected 2"; return; fi
  if ! grep -qF -- "$want" "$work/stderr"; then
    bad "$name: stderr lacks '$want': $(cat "$work/stderr")"; return
  fi
  if [ -s "$work/stdout" ]; then bad "$name: printed on stdout"; return; fi
  ok
}

json_get() {  # json_get FILE PYTHON_EXPR (d is the document)
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print($2)" "$1"
}

small=(--set lps=20 --set end_time_s=5)

# run with an experiment file and --out
if "$bin" run "$src/experiments/phold.json" "${small[@]}" --out "$work/a.json" && [ -s "$work/a.json" ]; then
  ok
else
  bad "run --out wrote nothing"
fi
[ "$(json_get "$work/a.json" 'd["kind"], d["seed"], d["run"], d["config"]["lps"]')" = "phold 1 0 20" ] \
  && ok || bad "result document fields"
[ "$(json_get "$work/a.json" 'sorted(d.keys())')" = \
  "['build', 'config', 'description', 'experiment', 'kind', 'metrics', 'run', 'seed', 'timing']" ] \
  && ok || bad "result document keys"

# the same file, seed and run give byte-identical output outside "timing"
"$bin" run "$src/experiments/phold.json" "${small[@]}" --out "$work/b.json"
strip='json.dumps({k: v for k, v in d.items() if k != "timing"})'
[ "$(json_get "$work/a.json" "$strip")" = "$(json_get "$work/b.json" "$strip")" ] \
  && ok || bad "reruns differ outside timing"
"$bin" run "$src/experiments/phold.json" "${small[@]}" --seed 2 --run 3 --out "$work/c.json"
[ "$(json_get "$work/c.json" 'd["seed"], d["run"]')" = "2 3" ] && ok || bad "--seed/--run not applied"
[ "$(json_get "$work/a.json" 'd["metrics"]["fingerprint"]')" != \
  "$(json_get "$work/c.json" 'd["metrics"]["fingerprint"]')" ] && ok || bad "--seed had no effect"

# run with no file runs the embedded default and prints to stdout
"$bin" run --set climb=false --set duration_s=20 >"$work/default.json" && \
  [ "$(json_get "$work/default.json" 'd["experiment"], d["kind"]')" = "mission mission" ] \
  && ok || bad "default experiment"

# validate and describe
"$bin" validate "$src/experiments/phold.json" | grep -q "ok" && ok || bad "validate ok file"
for f in "$src"/experiments/*.json; do
  "$bin" validate "$f" >/dev/null 2>"$work/err" && ok || bad "validate $f: $(cat "$work/err")"
done
"$bin" describe phold | grep -q "lps  (integer, unit 1, default 1000, in \[1, 100000000\])" \
  && ok || bad "describe phold"
"$bin" describe | grep -q "phold" && ok || bad "describe lists kinds"

# help: the overview and every command's help on stdout, exit 0, nothing on stderr
for a in --help -h help; do
  "$bin" $a >"$work/h" 2>"$work/he" && [ ! -s "$work/he" ] && grep -q "gremlins sweep FILE" "$work/h" \
    && grep -q "gremlins help COMMAND" "$work/h" && ok || bad "gremlins $a"
done
declare -A opts=([run]="--set --seed --run --out --trace" [sweep]="--set --jobs --out --resume --quiet"
  [validate]="--set" [resolve]="--set --seed --run" [describe]="--json"
  [replay]="--out --budget-mb --pose-tolerance-m")
for c in run sweep validate resolve describe replay; do
  "$bin" $c --help >"$work/h1" 2>"$work/he" && "$bin" help $c >"$work/h2" && "$bin" $c -h >"$work/h3" \
    && [ ! -s "$work/he" ] && cmp -s "$work/h1" "$work/h2" && cmp -s "$work/h1" "$work/h3" \
    && grep -q "^usage: gremlins $c" "$work/h1" && grep -q "^examples\?:" "$work/h1" \
    && grep -q "^  gremlins $c " "$work/h1" && ok || bad "$c --help"
  for o in ${opts[$c]}; do grep -qE "^  (-., )?$o( |$)" "$work/h1" && ok || bad "$c --help lacks $o"; done
  grep -qF "gremlins $c" <("$bin" --help) && ok || bad "--help lacks $c"
done
"$bin" run experiments/none.json --seed x --help >"$work/h1" 2>&1 && grep -q "^usage: gremlins run" "$work/h1" \
  && ok || bad "--help beside other arguments"
expect_fail "unknown option" "unrecognised option '--frobnicate'" run --frobnicate
expect_fail "unknown option of describe" "unrecognised option '--jsn'" describe mission --jsn
expect_fail "help for an unknown command" "unknown command \"frobnicate\"" help frobnicate
expect_fail "--help of an unknown command" "unknown command \"frobnicate\"" frobnicate --help

# describe --json: parses, every kind; own keys first; the text lists the same keys in the
# same order, under one heading per group
"$bin" describe --json >"$work/kinds.json" && "$bin" describe >"$work/kinds.txt" && python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
text = [l.split()[0] for l in open(sys.argv[2]).read().splitlines()[1:]]
assert [k["kind"] for k in d["kinds"]] == text and all(k["summary"] for k in d["kinds"]), text
' "$work/kinds.json" "$work/kinds.txt" && ok || bad "describe --json (kinds)"
for k in $(python3 -c 'import json,sys; print(" ".join(k["kind"] for k in json.load(open(sys.argv[1]))["kinds"]))' "$work/kinds.json"); do
  "$bin" describe "$k" --json >"$work/k.json" && "$bin" describe "$k" >"$work/k.txt" && python3 -c '
import json, re, sys
d = json.load(open(sys.argv[1]))
lines = open(sys.argv[2]).read().splitlines()
assert d["kind"] == sys.argv[3] and d["summary"], d["kind"]
ps = d["params"]
assert ps, "no params"
for p in ps:
    assert set(p) == {"key", "type", "unit", "default", "range", "doc", "own", "group"}, p
    assert p["own"] == (p["group"] is None), p
own = [p["own"] for p in ps]
assert own == sorted(own, reverse=True), "an own key after a shared one"
groups = [p["group"] for p in ps if not p["own"]]
assert [g["path"] for g in d["groups"]] == list(dict.fromkeys(groups)), (d["groups"], groups)
end = lines.index("metrics:") if "metrics:" in lines else len(lines)
keys = [m.group(1) for m in (re.match(r"  (\S+)  \(", l) for l in lines[:end]) if m]
assert keys == [p["key"] for p in ps], "text and JSON list different keys"
heads = [l for l in lines[2:end] if not l.startswith(" ")]
shared = heads[1:] if any(own) else heads
assert not any(own) or heads[0] == "own parameters:", heads
assert shared == ["shared parameters, %s.*: %s" % (g["path"], g["doc"]) for g in d["groups"]], heads
mtext = [l.strip() for l in lines[end + 1:] if l.startswith("  ") and not l.startswith("   ")]
assert mtext == [m["name"] for m in d["metrics"]], "text and JSON list different metrics"
assert all({"name", "doc"} <= set(m) <= {"name", "doc", "categorical"} for m in d["metrics"])
' "$work/k.json" "$work/k.txt" "$k" && ok || bad "describe $k --json"
done
"$bin" describe election --json | python3 -c '
import json, sys
ps = json.load(sys.stdin)["params"]
own = ["robots", "snr_db", "duration_s", "layout", "series_max_points", "power_up", "interval_s", "window_s"]
assert [p["key"] for p in ps[:len(own)]] == own
assert all(p["own"] for p in ps[:len(own)]) and {p["group"] for p in ps[len(own):]} == {"phy", "mac"}
' && ok || bad "describe election --json: its own keys first"

# bad input: exit 2, one message naming file and key, no output file
printf '{"kind": "phold", "lsp": 10}' >"$work/typo.json"
expect_fail "unknown key" "typo.json: unknown key 'lsp': did you mean 'lps'?" run "$work/typo.json" --out "$work/never.json"
[ ! -e "$work/never.json" ] && ok || bad "output file created on bad input"
printf '{"kind": "phold", "lps": "ten"}' >"$work/type.json"
expect_fail "wrong type" "type.json: key 'lps': expected an integer in [1, 100000000], got \"ten\"" run "$work/type.json"
printf '{"kind": "phold", "lookahead_s": -1}' >"$work/range.json"
expect_fail "out of range" "range.json: key 'lookahead_s': expected a number in [0, 1000000], got -1" validate "$work/range.json"
printf '{"kind": "phold", ' >"$work/broken.json"
expect_fail "malformed" "broken.json: malformed JSON" run "$work/broken.json"
# a key given twice in one object: an error naming the key and both places, not "last wins"
printf '{"kind": "phold",\n "lps": 10,\n "lps": 20}' >"$work/dup.json"
expect_fail "duplicate key" "dup.json: duplicate key 'lps' at line 3, column 2 (first at line 2, column 2)" \
  run "$work/dup.json" --out "$work/never.json"
[ ! -e "$work/never.json" ] && ok || bad "output file created for a duplicate key"
expect_fail "duplicate key in --set" "--set alliance: duplicate key 'alliance.theta' at line 1, column 14" \
  run "$src/experiments/alliance-takeover.json" --set 'alliance={"theta": 1, "theta": 2}'
printf '{"base": {"kind": "phold"}, "grid": {"lps": [1, 2], "lps": [3]}}' >"$work/dupsweep.json"
expect_fail "duplicate key in a sweep" "dupsweep.json: duplicate key 'grid.lps' at line 1" \
  validate "$work/dupsweep.json"
expect_fail "unreadable" "$work/absent.json: cannot read file" run "$work/absent.json"
expect_fail "override" "(--set lps): key 'lps'" run "$src/experiments/phold.json" --set lps=0
expect_fail "bad --set" "expected dotted.key=value" run --set lps
expect_fail "unknown kind" "did you mean \"phold\"" describe phodl
expect_fail "unknown command" "unknown command" frobnicate
"$bin" run "$src/experiments/phold.json" "${small[@]}" --out "$work/nodir/x.json" 2>/dev/null
[ $? -ne 0 ] && [ ! -e "$work/nodir" ] && ok || bad "--out into a missing directory"
# --trace: JSON lines with a versioned header; nothing written on bad input
"$bin" run "$src/experiments/alliance-takeover.json" --trace "$work/t.trace" --out "$work/t.json" \
  && [ "$(head -1 "$work/t.trace" | python3 -c 'import json,sys; d=json.load(sys.stdin); print(d["format"], d["version"], d["kind"])')" = \
       "gremlins-trace 2 alliance-takeover" ] && ok || bad "--trace header"
python3 -c '
import json, sys
evs = [json.loads(l) for l in open(sys.argv[1]).readlines()[1:]]
assert evs and all("t" in e and "ev" in e for e in evs)
assert [e["t"] for e in evs] == sorted(e["t"] for e in evs)
assert {"activate", "deactivate", "motivation", "board"} <= {e["ev"] for e in evs}
' "$work/t.trace" && ok || bad "--trace events"
# the climb's trace: gait states, samples and the outcome; none in the metrics
"$bin" run "$src/experiments/climb.json" --trace "$work/c.trace" --out "$work/c.json" \
  && PYTHONPATH="$src/python" python3 -c '
import json, sys
from gremlins.trace import read_trace
h, evs = read_trace(sys.argv[1])
assert h["kind"] == "climb" and h["robots"] == 3 and h["staircase"]["steps"] == 3
assert [e["t"] for e in evs] == sorted(e["t"] for e in evs)
kinds = {e["ev"] for e in evs}
assert {"climb", "climb_sample", "climb_end", "end"} <= kinds, kinds
climbs = [e for e in evs if e["ev"] == "climb"]
states = [e["state"] for e in climbs]
assert states[0] == 0 and states[-1] == 8 and len(states) >= 9 and 7 in states, states
assert all(len(e["lifts"]) == 3 and set(e["lifts"]) <= {-1, 0, 1} for e in climbs)
assert evs[-2]["ev"] == "climb_end" and evs[-2]["outcome"] == "success" and evs[-1]["ev"] == "end"
m = json.load(open(sys.argv[2]))["metrics"]
assert "trace" not in m and m["outcome"] == "success"
' "$work/c.trace" "$work/c.json" && ok || bad "climb --trace records"
# the mission's trace: the climb's gait states and samples on the mission's clock, battery
# at the pose rate; the metrics outside the climb are those of the untraced run
"$bin" run "$src/experiments/mission.json" --trace "$work/m.trace" --out "$work/m.json" \
  && "$bin" run "$src/experiments/mission.json" --out "$work/m0.json" \
  && PYTHONPATH="$src/python" python3 -c '
import json, sys
from gremlins.trace import read_trace
h, evs = read_trace(sys.argv[1])
assert h["kind"] == "mission" and h["pose_rate_hz"] == 2 and h["staircase"]["pitch_m"] > 0
assert [e["t"] for e in evs] == sorted(e["t"] for e in evs)
m, m0 = (json.load(open(p))["metrics"] for p in sys.argv[2:4])
climbs = [e for e in evs if e["ev"] == "climb"]
samples = [e for e in evs if e["ev"] == "climb_sample"]
assert climbs and samples and climbs[0]["t"] >= m["chain_time_s"], (len(climbs), len(samples))
assert climbs[0]["chain"] and sorted(climbs[0]["chain"]) == [0, 1, 2]
assert all(len(s["base_z_m"]) == 3 for s in samples)
end = [e for e in evs if e["ev"] == "climb_end"][0]
assert abs(end["t"] - (m["chain_time_s"] + m["climb"]["time_s"])) < 1.0, (end["t"], m["chain_time_s"])
# battery: every robot at 2 Hz until the chain forms (and at each phase change)
for r in range(3):
    b = [e["t"] for e in evs if e["ev"] == "battery" and e["robot"] == r and e["t"] <= m["chain_time_s"]]
    assert len(b) >= 2 * m["chain_time_s"] - 2 and max(y - x for x, y in zip(b, b[1:])) <= 0.5 + 1e-9, len(b)
for k in m:
    if k not in ("climb", "charge_used_ah", "kernel_events", "simulated_s"):
        assert m[k] == m0[k], k
' "$work/m.trace" "$work/m.json" "$work/m0.json" && ok || bad "mission --trace records"
expect_fail "trace on bad input" "key 'alliance.psi_s'" run "$src/experiments/alliance-takeover.json" \
  --set alliance.psi_s=100 --trace "$work/never.trace"
[ ! -e "$work/never.trace" ] && ok || bad "trace written on bad input"
"$bin" run "$src/experiments/phold.json" "${small[@]}" --trace "$work/p.trace" >/dev/null \
  && [ "$(wc -l <"$work/p.trace")" -eq 1 ] && ok || bad "a kind without events writes the header only"
# replay: one self-contained page from a trace; bad traces and usage exit 2, write nothing
"$bin" replay "$work/t.trace" -o "$work/t.html" 2>/dev/null && grep -q 'window.gremlinsReplay' "$work/t.html" \
  && ! grep -Eq '(src|href)="https?://' "$work/t.html" && ok || bad "replay of a trace"
printf '{"format":"gremlins-trace","version":3}\n' >"$work/v3.trace"
expect_fail "replay of version 3" "v3.trace: line 1: key 'version': expected 1 or 2, got 3" \
  replay "$work/v3.trace" -o "$work/v3.html"
[ ! -e "$work/v3.html" ] && ok || bad "replay wrote a page for a bad trace"
printf '{"format":"gremlins-trace","version":2}\n{"t":1}\n' >"$work/bad.trace"
expect_fail "replay of a bad line" "bad.trace: line 2: expected an event object" replay "$work/bad.trace" -o "$work/b.html"
expect_fail "replay without -o" "replay needs -o PAGE.html" replay "$work/t.trace"
expect_fail "replay of a missing file" "nope.trace: cannot open the trace" replay "$work/nope.trace" -o "$work/n.html"

ls -A "$work" | grep -q '\.tmp-' && bad "temporary file left behind" || ok

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
