#!/usr/bin/env python3
"""Checks the code-shape limits of the C++ sources under src/.

    scripts/house_shape.py [ROOT] [--max-file 600] [--max-function 150] [--max-sim-share 0.3333]

Reports (a) every src/ C++ file (*.cpp, *.hpp) longer than --max-file lines, (b) every
function body longer than --max-function lines, measured from the first line of its
signature to its closing brace, and (c) the share of the src/ C++ lines that lie in src/sim
(subdirectories included) when it exceeds --max-sim-share. Prints one line per violation
and exits 1, or prints a one-line summary and exits 0.

The function finder is a brace-matching heuristic, not a parser: comments, string and
character literals (raw strings and digit separators included) and preprocessor lines are
blanked first; then a brace block is a function when its opening brace follows a `)`
(optionally followed by qualifiers such as const, noexcept, override, mutable or a
trailing `-> type`) that does not close an if/for/while/switch/catch condition, or when it
is the body of a lambda (`[...] {`). Namespaces, classes, structs, enums, initializer lists
and plain blocks are not functions.
"""

import argparse
import os
import re
import sys

QUALIFIERS = {
    "const",
    "noexcept",
    "override",
    "final",
    "mutable",
    "volatile",
    "constexpr",
    "consteval",
    "&",
    "&&",
}
CONTROL = {"if", "for", "while", "switch", "catch", "constexpr"}

TOKEN = re.compile(
    r"[A-Za-z_][A-Za-z_0-9]*|::|->|&&|\|\||<=>|[<>!=+\-*/%^&|]=|<<|>>|[0-9][0-9A-Za-z_.']*|\S"
)


def blank(text):
    """Returns text with comments, literals and preprocessor lines replaced by spaces
    (newlines kept, so that offsets map to the same lines)."""
    out = list(text)
    n = len(text)
    i = 0
    line_start = True  # only whitespace since the last newline

    def wipe(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = text[i]
        if c == "\n":
            line_start = True
            i += 1
            continue
        if line_start and c == "#":
            # A preprocessor directive, with its continuation lines.
            j = i
            while j < n:
                if text[j] == "\n" and text[j - 1] != "\\":
                    break
                if text.startswith("/*", j):
                    e = text.find("*/", j + 2)
                    j = n if e < 0 else e + 2
                    continue
                if text.startswith("//", j):
                    e = text.find("\n", j)
                    j = n if e < 0 else e
                    continue
                j += 1
            wipe(i, j)
            i = j
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            wipe(i, j)
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            wipe(i, j)
            i = j
            continue
        if c == '"':
            # A raw string R"delim( ... )delim", with an optional u8/u/U/L prefix.
            k = i - 1
            if k >= 0 and text[k] == "R":
                p = k - 1
                while p >= 0 and text[p] in "u8UL":
                    p -= 1
                if p < 0 or not (text[p].isalnum() or text[p] == "_"):
                    open_paren = text.find("(", i + 1)
                    delim = text[i + 1 : open_paren]
                    end = text.find(")" + delim + '"', open_paren + 1)
                    j = n if end < 0 else end + len(delim) + 2
                    wipe(i + 1, j - 1)
                    i = j
                    continue
            j = i + 1
            while j < n and text[j] != '"' and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            wipe(i + 1, min(j, n))
            i = j + 1
            continue
        if c == "'":
            # A digit separator (100'000) when the token it is in starts with a digit.
            p = i - 1
            while p >= 0 and (text[p].isalnum() or text[p] in "_.'"):
                p -= 1
            if p + 1 < i and text[p + 1].isdigit():
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != "'" and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            wipe(i + 1, min(j, n))
            i = j + 1
            continue
        i += 1
    return "".join(out)


class Tok:
    __slots__ = ("s", "pos", "match")

    def __init__(self, s, pos):
        self.s = s
        self.pos = pos
        self.match = -1


def tokenize(code):
    toks = [Tok(m.group(0), m.start()) for m in TOKEN.finditer(code)]
    stack = []
    pairs = {")": "(", "]": "[", "}": "{"}
    for idx, t in enumerate(toks):
        if t.s in "([{":
            stack.append(idx)
        elif t.s in pairs:
            # Pop to the nearest opener of the same kind (tolerates stray brackets).
            k = len(stack) - 1
            while k >= 0 and toks[stack[k]].s != pairs[t.s]:
                k -= 1
            if k >= 0:
                o = stack[k]
                del stack[k:]
                t.match = o
                toks[o].match = idx
    return toks


def head_start(toks, brace):
    """Index of the first token of the statement head that ends at toks[brace]."""
    i = brace - 1
    while i >= 0:
        s = toks[i].s
        if s in (")", "]") and toks[i].match >= 0:
            i = toks[i].match - 1
            continue
        if s in (";", "{", "}", "(", "[", ","):
            if s == "," and not inside_parens(toks, i):
                # A depth-0 comma of a constructor's initializer list or of template
                # arguments: the head goes on.
                i -= 1
                continue
            break
        i -= 1
    return i + 1


def inside_parens(toks, comma):
    """Whether a comma lies inside an open ( or [ (found by scanning back)."""
    i = comma - 1
    while i >= 0:
        s = toks[i].s
        if s in (")", "]", "}") and toks[i].match >= 0:
            i = toks[i].match - 1
            continue
        if s in ("(", "["):
            return True
        if s in (";", "{", "}"):
            return False
        i -= 1
    return False


def classify(toks, start, brace):
    """('function', name) or (None, None) for the block opened at toks[brace]."""
    end = brace  # exclusive
    # A trailing return type: cut the head at a depth-0 `->`.
    i = start
    arrow = -1
    while i < end:
        t = toks[i]
        if t.s in ("(", "[", "{") and t.match > i:
            i = t.match + 1
            continue
        if t.s == "->" and trailing_return(toks, start, i):
            arrow = i
        i += 1
    if arrow > start:
        end = arrow
    # Strip qualifiers, noexcept(...) included.
    while end > start:
        s = toks[end - 1].s
        if s in QUALIFIERS:
            end -= 1
            continue
        if s == ")" and toks[end - 1].match > start:
            o = toks[end - 1].match
            if toks[o - 1].s in ("noexcept", "throw"):
                end = o - 1
                continue
        break
    if end <= start:
        return None, None
    last = toks[end - 1]
    if last.s == "]":
        o = last.match
        if o < 0 or (o > 0 and toks[o - 1].s == "["):  # [[attribute]]
            return None, None
        return "function", lambda_name(toks, start, o)
    if last.s != ")" or last.match < 0:
        return None, None
    o = last.match
    before = toks[o - 1].s if o > start else ""
    if before in CONTROL:
        return None, None
    if before == "]" or before == ">" and is_lambda_template(toks, o - 1):
        j = toks[o - 1].match if before == "]" else lambda_intro(toks, o - 1)
        return "function", lambda_name(toks, start, j)
    return "function", function_name(toks, start, end)


def trailing_return(toks, start, arrow):
    """Whether the `->` at toks[arrow] follows a parameter list (and qualifiers), not an
    object of a member access."""
    j = arrow - 1
    while j >= start and toks[j].s in QUALIFIERS:
        j -= 1
    return j >= start and toks[j].s == ")"


def is_lambda_template(toks, gt):
    return lambda_intro(toks, gt) >= 0


def lambda_intro(toks, gt):
    """For `[...]<...>(`, the index of the `[`, else -1."""
    depth = 0
    i = gt
    while i >= 0:
        s = toks[i].s
        if s == ">":
            depth += 1
        elif s == "<":
            depth -= 1
            if depth == 0:
                if i > 0 and toks[i - 1].s == "]":
                    return toks[i - 1].match
                return -1
        elif s in (";", "{", "}"):
            return -1
        i -= 1
    return -1


def lambda_name(toks, start, intro):
    if intro >= 2 and intro - 2 >= start and toks[intro - 1].s == "=":
        name = toks[intro - 2].s
        if re.match(r"[A-Za-z_]", name):
            return name + " (lambda)"
    return "lambda"


def is_ident(s):
    return re.match(r"[A-Za-z_]", s) is not None


def function_name(toks, start, end):
    """The (qualified) name before the first depth-0 parenthesised group of the head,
    which holds the parameters."""
    i = start
    while i < end and toks[i].s != "(":
        if toks[i].s in ("[", "{") and toks[i].match > i:
            i = toks[i].match
        i += 1
    if i >= end:
        return "?"
    j = i - 1
    name = ""
    if j - 2 >= start and toks[j].s == ")" and toks[j - 1].s == "(" and toks[j - 2].s == "operator":
        name, j = "operator()", j - 3
    elif j - 1 >= start and not is_ident(toks[j].s) and toks[j - 1].s == "operator":
        name, j = "operator" + toks[j].s, j - 2
    elif j >= start and is_ident(toks[j].s):
        name, j = toks[j].s, j - 1
        if j >= start and toks[j].s == "~":
            name, j = "~" + name, j - 1
    while j - 1 >= start and toks[j].s == "::" and is_ident(toks[j - 1].s):
        name, j = toks[j - 1].s + "::" + name, j - 2
    return name or "?"


def functions(text):
    """(name, first line, last line) of every function body in a C++ source text."""
    code = blank(text)
    toks = tokenize(code)
    line_of = LineIndex(code)
    found = []
    for idx, t in enumerate(toks):
        if t.s != "{" or t.match < 0:
            continue
        start = head_start(toks, idx)
        kind, name = classify(toks, start, idx)
        if kind != "function":
            continue
        # Skip access-specifier labels that open the head.
        first = start
        while (
            first + 1 < idx
            and toks[first].s in ("public", "private", "protected")
            and toks[first + 1].s == ":"
        ):
            first += 2
        found.append((name, line_of(toks[first].pos), line_of(toks[t.match].pos)))
    return found


class LineIndex:
    def __init__(self, code):
        self.starts = [0]
        for m in re.finditer("\n", code):
            self.starts.append(m.end())

    def __call__(self, pos):
        lo, hi = 0, len(self.starts)
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if self.starts[mid] <= pos:
                lo = mid
            else:
                hi = mid
        return lo + 1


def sources(root):
    src = os.path.join(root, "src")
    for dirpath, dirnames, filenames in os.walk(src):
        dirnames.sort()
        for f in sorted(filenames):
            if f.endswith((".cpp", ".hpp")):
                yield os.path.join(dirpath, f)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("root", nargs="?", default=".", help="repository root (default .)")
    ap.add_argument("--max-file", type=int, default=600)
    ap.add_argument("--max-function", type=int, default=150)
    ap.add_argument("--max-sim-share", type=float, default=0.3333)
    a = ap.parse_args(argv)
    root = a.root
    if not os.path.isdir(os.path.join(root, "src")):
        print(f"{root}: no src/ directory", file=sys.stderr)
        return 2
    violations = []
    total = sim = files = funcs = 0
    sim_dir = os.path.join(root, "src", "sim") + os.sep
    for path in sources(root):
        rel = os.path.relpath(path, root)
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        lines = len(text.splitlines())
        files += 1
        total += lines
        if path.startswith(sim_dir):
            sim += lines
        if lines > a.max_file:
            violations.append(f"{rel}:1: file is {lines} lines (> {a.max_file})")
        for name, first, last in functions(text):
            funcs += 1
            n = last - first + 1
            if n > a.max_function:
                violations.append(f"{rel}:{first}: function {name} is {n} lines (> {a.max_function})")
    share = sim / total if total else 0.0
    if share > a.max_sim_share:
        violations.append(
            f"src/sim: {sim} of {total} src/ lines ({share:.4f} > {a.max_sim_share:g})"
        )
    for v in violations:
        print(v)
    if violations:
        return 1
    print(
        f"house shape ok: {files} files, {funcs} functions, {total} lines "
        f"(limits {a.max_file} lines per file, {a.max_function} per function), "
        f"src/sim share {share:.4f} <= {a.max_sim_share:g}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
