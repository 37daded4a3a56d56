"""Small helpers shared by the plotting scripts: reading result documents and sweep
results, dotted metric paths, means with Student-t 95% confidence intervals."""
import json
import math
import os


def load_results(paths):
    """Result documents from `gremlins run` JSON files and/or sweep results.jsonl files
    (lines whose status is not "ok" are skipped). Raises ValueError naming the file."""
    docs = []
    for p in paths:
        try:
            with open(p, encoding="utf-8") as f:
                if p.endswith(".jsonl"):
                    for n, line in enumerate(f, start=1):
                        if not line.strip():
                            continue
                        try:
                            d = json.loads(line)
                        except json.JSONDecodeError as e:
                            raise ValueError(f"{p}: line {n}: expected a JSON object: {e}") from None
                        if d.get("status", "ok") == "ok":
                            docs.append(d)
                else:
                    d = json.load(f)
                    if not isinstance(d, dict) or "metrics" not in d:
                        raise ValueError(f"{p}: expected a result document with 'metrics'")
                    docs.append(d)
        except OSError as e:
            raise ValueError(f"{p}: cannot read: {e.strerror}") from None
        except json.JSONDecodeError as e:
            raise ValueError(f"{p}: expected JSON: {e}") from None
    return docs


def get_path(doc, dotted):
    """doc["a"]["b"] for "a.b"; dotted keys of a sweep point are tried whole first."""
    if isinstance(doc, dict) and dotted in doc:
        return doc[dotted]
    cur = doc
    for part in dotted.split("."):
        if not isinstance(cur, dict) or part not in cur:
            return None
        cur = cur[part]
    return cur


def metric(doc, dotted):
    """A numeric metric (booleans count as 0/1), or None."""
    v = get_path(doc.get("metrics", {}), dotted)
    if isinstance(v, bool):
        return float(v)
    return float(v) if isinstance(v, (int, float)) else None


def t95(n):
    """Student-t 0.975 quantile for n - 1 degrees of freedom (n >= 2)."""
    try:
        from scipy.stats import t
        return float(t.ppf(0.975, n - 1))
    except ImportError:  # normal approximation
        return 1.96


def mean_ci(values):
    """(mean, half-width of the 95% interval or 0 for one value, n)."""
    xs = [v for v in values if v is not None and not math.isnan(v)]
    n = len(xs)
    if n == 0:
        return float("nan"), 0.0, 0
    m = sum(xs) / n
    if n == 1:
        return m, 0.0, 1
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, t95(n) * sd / math.sqrt(n), n


def safe_name(text):
    """A file-name part: letters, digits and ._=- kept, anything else as _."""
    return "".join(c if c.isalnum() or c in "._=-" else "_" for c in str(text))


def figure_stem(sweep, metric, where=None, style=None):
    """The file stem every sweep plot uses: SWEEP_METRIC[_KEY=VALUE...][_STYLE].

    The --where values are part of the name, so plots of two slices of one sweep never
    overwrite each other; STYLE names the kind of picture (map, multiples)."""
    parts = [safe_name(sweep), safe_name(metric)]
    for k, v in (where or {}).items():
        text = f"{v:g}" if isinstance(v, float) else v if isinstance(v, str) else json.dumps(v)
        parts.append(safe_name(f"{k}={text}"))
    if style:
        parts.append(style)
    return "_".join(parts)


def sweep_name(results_path, runs):
    """The sweep's name: sweep.json beside results.jsonl, else the runs' experiment name."""
    side = os.path.join(os.path.dirname(os.path.abspath(results_path)), "sweep.json")
    try:
        with open(side, encoding="utf-8") as f:
            name = json.load(f).get("sweep")
        if isinstance(name, str) and name:
            return name
    except (OSError, json.JSONDecodeError):
        pass
    return runs[0].get("experiment", "sweep") if runs else "sweep"


def die(message):
    """Bad input: one message on stderr, exit status 2, nothing written."""
    import sys
    print(message, file=sys.stderr)
    sys.exit(2)
