#!/usr/bin/env python3
"""The golden-output corpus: run every case of tests/golden/cases.json and compare.

Each case is an experiment (or sweep) document kept in tests/golden/cases/. The expected
outputs live in tests/golden/expected/: the whole result document without its `timing`
and `build` fields (so the echoed `config` is guarded too), the trace where the case asks
for one, every file a sweep writes (JSON without `timing`/`build`, text as is), and the
text of `gremlins describe` for every kind.

  golden.py --bin BUILD/apps/gremlins [--root REPO] [--jobs N] [CASE...]
  golden.py --bin ... --rebaseline [CASE...]     (only through scripts/golden.sh)

On a mismatch it names the case, the first differing key path of a document, or the first
differing record (line) of a trace with the first differing key in it. Exit 0 when every
case matches, 1 on a mismatch, 2 on a usage or corpus error. Standard library only.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

STRIP = ("timing", "build")


def load_json(text, what):
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise RuntimeError(f"{what}: not JSON ({e})")


def strip(doc):
    if isinstance(doc, dict):
        return {k: v for k, v in doc.items() if k not in STRIP}
    return doc


def dump(doc):
    return json.dumps(doc, indent=1, ensure_ascii=False) + "\n"


def first_difference(want, got, path="$"):
    """The first place where two JSON values differ (key order and number type count)."""
    if type(want) is not type(got):
        return f"{path}: expected {json.dumps(want)[:120]}, got {json.dumps(got)[:120]}"
    if isinstance(want, dict):
        wk, gk = list(want), list(got)
        for i in range(max(len(wk), len(gk))):
            if i >= len(wk):
                return f"{path}: unexpected key '{gk[i]}'"
            if i >= len(gk):
                return f"{path}: missing key '{wk[i]}'"
            if wk[i] != gk[i]:
                if wk[i] not in got:
                    return f"{path}: missing key '{wk[i]}'"
                if gk[i] not in want:
                    return f"{path}: unexpected key '{gk[i]}'"
                return f"{path}: key '{wk[i]}' expected at position {i}, got '{gk[i]}'"
            d = first_difference(want[wk[i]], got[gk[i]], f"{path}.{wk[i]}")
            if d:
                return d
        return None
    if isinstance(want, list):
        for i in range(min(len(want), len(got))):
            d = first_difference(want[i], got[i], f"{path}[{i}]")
            if d:
                return d
        if len(want) != len(got):
            return f"{path}: expected {len(want)} elements, got {len(got)}"
        return None
    if want != got:
        return f"{path}: expected {json.dumps(want)[:200]}, got {json.dumps(got)[:200]}"
    return None


def trace_difference(want, got):
    wl, gl = want.splitlines(), got.splitlines()
    for i in range(min(len(wl), len(gl))):
        if wl[i] != gl[i]:
            try:
                d = first_difference(json.loads(wl[i]), json.loads(gl[i]))
            except json.JSONDecodeError:
                d = None
            return f"record {i + 1} (line {i + 1}): {d or 'text differs'}\n" \
                   f"    expected: {wl[i][:200]}\n    got:      {gl[i][:200]}"
    if len(wl) != len(gl):
        return f"expected {len(wl)} records, got {len(gl)} (first extra or missing: line " \
               f"{min(len(wl), len(gl)) + 1})"
    return None


class Case:
    def __init__(self, name, spec, root):
        self.name = name
        self.doc = root / "cases" / spec["doc"]
        self.args = list(spec.get("args", []))
        self.trace = bool(spec.get("trace", False))
        self.sweep = bool(spec.get("sweep", False))
        if not self.doc.is_file():
            raise RuntimeError(f"cases.json: case '{name}': no document {self.doc}")


def run_case(case, binary):
    """Returns {output file name: text} for one case."""
    with tempfile.TemporaryDirectory(prefix="golden-") as tmp:
        tmp = pathlib.Path(tmp)
        env = dict(os.environ)
        if case.sweep:
            out = tmp / "sweep"
            cmd = [binary, "sweep", str(case.doc), "--out", str(out), "--jobs", "2", "--quiet"]
            p = subprocess.run(cmd + case.args, capture_output=True, text=True, env=env)
            if p.returncode != 0:
                raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
            files = {}
            for f in sorted(out.rglob("*")):
                if not f.is_file():
                    continue
                rel = f.relative_to(out).as_posix()
                text = f.read_text()
                if f.suffix == ".json":
                    files[rel] = strip(load_json(text, rel))
                elif f.suffix == ".jsonl":
                    files[rel] = [strip(load_json(ln, f"{rel}: line {i + 1}"))
                                  for i, ln in enumerate(text.splitlines()) if ln.strip()]
                else:
                    files[rel] = text
            return {f"{case.name}.sweep.json": dump(files)}
        # Every case runs with and without --trace: a trace must change no result.
        docs = []
        for traced in (False, True):
            cmd = [binary, "run", str(case.doc)] + case.args
            if traced:
                cmd += ["--trace", str(tmp / "run.trace")]
            p = subprocess.run(cmd, capture_output=True, text=True, env=env)
            if p.returncode != 0:
                raise RuntimeError(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr.strip()}")
            docs.append(strip(load_json(p.stdout, case.name)))
        d = first_difference(docs[0], docs[1])
        if d:
            raise RuntimeError(f"--trace changes the result: {d}")
        out = {f"{case.name}.json": dump(docs[0])}
        if case.trace:
            out[f"{case.name}.trace"] = (tmp / "run.trace").read_text()
        return out


def describe_outputs(binary):
    p = subprocess.run([binary, "describe"], capture_output=True, text=True, check=True)
    out = {"describe/kinds.txt": p.stdout}
    kinds = [ln.split()[0] for ln in p.stdout.splitlines()[1:] if ln.strip()]
    for k in kinds:
        q = subprocess.run([binary, "describe", k], capture_output=True, text=True, check=True)
        out[f"describe/{k}.txt"] = q.stdout
    return out


def compare(name, want, got):
    if name.endswith(".trace") or name.endswith(".txt"):
        if want == got:
            return None
        return trace_difference(want, got) if name.endswith(".trace") else \
            next((f"line {i + 1}: expected {a!r}, got {b!r}" for i, (a, b) in
                  enumerate(zip(want.splitlines(), got.splitlines())) if a != b),
                 "line count differs")
    if want == got:
        return None
    return first_difference(json.loads(want), json.loads(got)) or "text differs (formatting)"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--root", default=pathlib.Path(__file__).resolve().parent)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--rebaseline", action="store_true")
    ap.add_argument("cases", nargs="*")
    a = ap.parse_args()
    root = pathlib.Path(a.root)
    expected = root / "expected"
    try:
        spec = json.loads((root / "cases.json").read_text())
        cases = [Case(n, s, root) for n, s in spec["cases"].items()]
    except (OSError, RuntimeError, KeyError, json.JSONDecodeError) as e:
        print(f"golden: {root / 'cases.json'}: {e}", file=sys.stderr)
        return 2
    if a.cases:
        unknown = set(a.cases) - {c.name for c in cases} - {"describe"}
        if unknown:
            print(f"golden: unknown case(s): {', '.join(sorted(unknown))}", file=sys.stderr)
            return 2
        todo = [c for c in cases if c.name in a.cases]
    else:
        todo = cases
    with_describe = not a.cases or "describe" in a.cases

    results, errors = {}, []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        futs = {pool.submit(run_case, c, a.bin): c.name for c in todo}
        if with_describe:
            futs[pool.submit(describe_outputs, a.bin)] = "describe"
        for f in concurrent.futures.as_completed(futs):
            try:
                results[futs[f]] = f.result()
            except (RuntimeError, subprocess.CalledProcessError, OSError) as e:
                errors.append(f"{futs[f]}: {e}")
    if errors:
        for e in sorted(errors):
            print(f"golden: FAIL {e}", file=sys.stderr)
        return 1

    if a.rebaseline:
        if not a.cases and expected.exists():
            shutil.rmtree(expected)
        for name, outs in results.items():
            for fname, text in outs.items():
                p = expected / fname
                p.parent.mkdir(parents=True, exist_ok=True)
                p.write_text(text)
        print(f"golden: wrote {sum(len(o) for o in results.values())} expected outputs "
              f"for {len(results)} case(s) under {expected}")
        return 0

    failed = 0
    checked = 0
    for name in sorted(results):
        for fname, got in sorted(results[name].items()):
            p = expected / fname
            checked += 1
            if not p.exists():
                print(f"golden: FAIL {name}: no expected output {p} (rebaseline to add it)")
                failed += 1
                continue
            d = compare(fname, p.read_text(), got)
            if d:
                print(f"golden: FAIL {name}: {fname}: {d}")
                failed += 1
    if with_describe and not a.cases:
        want = {p.relative_to(expected).as_posix() for p in (expected / "describe").glob("*.txt")}
        stale = want - set(results.get("describe", {}))
        for s in sorted(stale):
            print(f"golden: FAIL describe: {s} is expected but the kind no longer exists")
            failed += 1
    print(f"golden: {checked - failed} of {checked} outputs match ({len(todo)} cases"
          f"{' + describe' if with_describe else ''})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
