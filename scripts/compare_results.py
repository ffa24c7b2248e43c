#!/usr/bin/python3
"""Compare two result trees of the project's tools, number by number.

usage: scripts/compare_results.py REFERENCE CANDIDATE [--rtol R] [--atol A] [--renames FILE]
                                  [--same-path REF=CAND ...] [--quiet]

Walks REFERENCE and compares every file with the one at the same relative path in CANDIDATE:
  *.csv                 header names and every value (numbers within rtol/atol, text equal); comment
                        lines are compared too, except the provenance line (program | version | commit)
  *.json, *.jsonl       every key and value, recursively; run-time keys (wall/cpu seconds, timings,
                        version, commit, the effective config and the command line's overrides) skipped
  *.h5                  every dataset (numbers within rtol/atol) and attribute, except provenance
                        attributes (version, git commit, effective config, overrides, creation time) and
                        the run-time ones of the JSON files
  *.txt, *.md, *.log    lines aligned by their words (numbers masked, runs of blanks taken as one, so
                        table alignment may follow the column names); the numbers of aligned lines are
                        compared within rtol/atol, passages whose words changed are listed as such;
                        lines with wall-clock times, dates or provenance and Markdown tables of wall
                        seconds are skipped
  *.toml                effective configurations: compared without their provenance comment lines
  *.png                 present in both (images are not compared pixel by pixel)
--renames FILE: a JSON object {"old name": "new name", ...} applied to CSV column names, JSON keys, HDF5
paths (a whole path, or each of its components), HDF5 attribute names and words of text lines of
REFERENCE before comparing (for an intended renaming of an output field). A name of one file or object
only: "FILE:column" for a CSV column of the files named FILE, "PATH@attribute" for an attribute of the
HDF5 object PATH (no leading slash).
--same-path REF=CAND: a path prefix in REFERENCE's strings that names the same place as CAND in the
candidate's (the two source trees, the two output directories); repeatable. Files whose name contains
"timing" (run times of the steps) are skipped.
Exit code 0 when every file matches, 1 otherwise (the differences are listed), 2 on bad arguments.
"""
import argparse
import difflib
import json
import math
import os
import re
import sys

NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")
RUNTIME_KEYS = {"wall_s", "cpu_s", "elapsed_s", "version", "git_commit", "commit", "effective_config",
                "set", "config_overrides", "created", "timings", "total_s", "time_s", "solve_s",
                "wall_time_s", "cpu_time_s", "build_s", "ring_build_s", "newmark_s", "created_utc",
                "steps_per_s"}
RUNTIME_KEY = re.compile(r"(^|_)(wall|cpu|setup)(_|$)|per_step_s$|steps_per_s$")
PROVENANCE_ATTRS = {"version", "git_commit", "effective_config", "config_overrides", "created",
                    "created_utc", "program", "command_line", "commit", "hostname"}
TIME_LINE = re.compile(r"(elapsed|ETA|wall|cpu time|\bin [0-9.]+ ?s\b|[0-9.]+ s\)|\bseconds?\b|"
                       r"version .* commit|commit [0-9a-f]{7,}|\d{4}-\d\d-\d\d|built in|took|timing|"
                       r"reproduce_paper: .*\(\d+ s\)|^\+ |steps/s)")


class Diff:
    def __init__(self, rtol, atol):
        self.rtol, self.atol = rtol, atol
        self.problems = []
        self.worst = 0.0
        self.values = 0
        self.passages = 0

    def number(self, where, a, b):
        self.values += 1
        if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
            return
        if a == b:
            return
        err = abs(a - b)
        scale = max(abs(a), abs(b))
        rel = err / scale if scale > 0 else 0.0
        self.worst = max(self.worst, rel if err > self.atol else 0.0)
        if not (err <= self.atol + self.rtol * scale):
            self.problems.append(f"{where}: {a!r} vs {b!r} (relative {rel:.3g})")

    def note(self, msg):
        self.problems.append(msg)

    def text(self, msg):
        self.problems.append(msg)
        self.passages += 1


def is_runtime_key(key):
    """Keys whose values are run times (or provenance), not results."""
    return key in RUNTIME_KEYS or bool(RUNTIME_KEY.search(key))


# (reference, candidate) path prefixes that name the same place: set by --same-path
PATH_ALIASES = []


def renamed(name, renames):
    return renames.get(name, name)


def renamed_path(path, renames):
    if path in renames:
        return renames[path]
    return "/".join(renames.get(c, c) for c in path.split("/"))


def same_words(line):
    """A line with its numbers as '#' and every run of blanks as one space."""
    return " ".join(NUMBER.sub("#", line).split())


def rename_words(line, renames):
    for old, new in PATH_ALIASES:
        line = line.replace(old, new)
    if not renames:
        return line
    return re.sub(r"[A-Za-z_][A-Za-z0-9_]*", lambda m: renames.get(m.group(0), m.group(0)), line)


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def compare_csv(path, a_path, b_path, d, renames):
    def read(p):
        comments, rows = [], []
        for line in open(p, encoding="utf-8"):
            line = line.rstrip("\n")
            if line.startswith("#"):
                if not re.search(r"version .*commit", line):
                    comments.append(line)
            elif line:
                rows.append(line.split(","))
        return comments, rows
    ca, ra = read(a_path)
    cb, rb = read(b_path)
    compare_lines(path + " (comments)", [rename_words(c, renames) for c in ca], cb, d)
    if not ra or not rb:
        if len(ra) != len(rb):
            d.note(f"{path}: {len(ra)} vs {len(rb)} rows")
        return
    base = os.path.basename(path)
    ha = [renames.get(f"{base}:{h}", renamed(h, renames)) for h in ra[0]]
    hb = rb[0]
    if ha != hb:
        d.note(f"{path}: columns differ: only in reference {sorted(set(ha) - set(hb))}, "
               f"only in candidate {sorted(set(hb) - set(ha))}" if set(ha) != set(hb)
               else f"{path}: column order differs")
    if len(ra) != len(rb):
        d.note(f"{path}: {len(ra) - 1} vs {len(rb) - 1} data rows")
    index = {h: i for i, h in enumerate(hb)}
    for r, (xa, xb) in enumerate(zip(ra[1:], rb[1:]), start=1):
        for i, h in enumerate(ha):
            if h not in index or i >= len(xa) or index[h] >= len(xb):
                continue
            va, vb = xa[i], xb[index[h]]
            na, nb = as_number(va), as_number(vb)
            if na is not None and nb is not None:
                d.number(f"{path}: row {r} {h}", na, nb)
            elif va != vb:
                d.note(f"{path}: row {r} {h}: {va!r} vs {vb!r}")


def compare_json_value(where, a, b, d, renames):
    if isinstance(a, dict) and isinstance(b, dict):
        a = {renamed(k, renames): v for k, v in a.items()}
        for k in sorted(set(a) | set(b)):
            if is_runtime_key(k):
                continue
            if k not in a or k not in b:
                d.note(f"{where}.{k}: only in {'candidate' if k in b else 'reference'}")
                continue
            compare_json_value(f"{where}.{k}", a[k], b[k], d, renames)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            d.note(f"{where}: {len(a)} vs {len(b)} entries")
        for i, (x, y) in enumerate(zip(a, b)):
            compare_json_value(f"{where}[{i}]", x, y, d, renames)
    elif isinstance(a, bool) or isinstance(b, bool):
        if a != b:
            d.note(f"{where}: {a!r} vs {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        d.number(where, float(a), float(b))
    elif isinstance(a, str) and isinstance(b, str):
        compare_lines(where, [rename_words(a, renames)], [b], d)
    elif a != b:
        d.note(f"{where}: {a!r} vs {b!r}")


def compare_json(path, a_path, b_path, d, renames):
    def load(p):
        text = open(p, encoding="utf-8").read()
        if p.endswith(".jsonl"):
            return [json.loads(line) for line in text.splitlines() if line.strip()]
        return json.loads(text)
    compare_json_value(path, load(a_path), load(b_path), d, renames)


def compare_lines(path, la, lb, d):
    """Lines aligned by their words (numbers masked): the numbers of matching lines are compared; lines
    that only one side has, or whose words differ, are listed as a changed passage."""
    la = [x for x in la if not TIME_LINE.search(x)]
    lb = [x for x in lb if not TIME_LINE.search(x)]
    wa, wb = [same_words(x) for x in la], [same_words(y) for y in lb]
    for op, i1, i2, j1, j2 in difflib.SequenceMatcher(None, wa, wb, autojunk=False).get_opcodes():
        if op == "equal":
            for i, j in zip(range(i1, i2), range(j1, j2)):
                for u, v in zip(NUMBER.findall(la[i]), NUMBER.findall(lb[j])):
                    d.number(f"{path}: line {j + 1}", float(u), float(v))
            continue
        old = "".join(f"\n    - {x}" for x in la[i1:i2])
        new = "".join(f"\n    + {y}" for y in lb[j1:j2])
        d.text(f"{path}: lines {j1 + 1}-{max(j2, j1 + 1)} of the candidate differ:{old}{new}")


def drop_timing_tables(lines):
    """Markdown tables whose header names wall-clock seconds ("wall s") are run times, not results."""
    out, skipping = [], False
    for x in lines:
        if x.startswith("|") and re.search(r"\bwall s\b", x):
            skipping = True
        elif skipping and not x.startswith("|"):
            skipping = False
        if not skipping:
            out.append(x)
    return out


def compare_text(path, a_path, b_path, d, renames):
    la = [rename_words(x.rstrip("\n"), renames) for x in open(a_path, encoding="utf-8", errors="replace")]
    lb = [x.rstrip("\n") for x in open(b_path, encoding="utf-8", errors="replace")]
    if path.endswith(".md"):
        la, lb = drop_timing_tables(la), drop_timing_tables(lb)
    if path.endswith(".toml"):
        la = [x for x in la if not x.startswith("#")]
        lb = [x for x in lb if not x.startswith("#")]
        # paths inside effective configs name the tree they ran from
        la = [re.sub(r'"/[^"]*/(configs/[^"]*)"', r'"\1"', x) for x in la]
        lb = [re.sub(r'"/[^"]*/(configs/[^"]*)"', r'"\1"', x) for x in lb]
    compare_lines(path, la, lb, d)


def compare_h5(path, a_path, b_path, d, renames):
    import h5py
    import numpy as np

    def collect(f):
        items = {}
        def visit(name, obj):
            items[name] = obj
        f.visititems(visit)
        return items

    def attrs(obj):
        return {k: obj.attrs[k] for k in obj.attrs if k not in PROVENANCE_ATTRS and not is_runtime_key(k)}

    def same_value(where, x, y):
        if isinstance(x, bytes):
            x = x.decode()
        if isinstance(y, bytes):
            y = y.decode()
        if isinstance(x, str) or isinstance(y, str):
            compare_lines(where, [rename_words(str(x), renames)], [str(y)], d)
            return
        ax, ay = np.asarray(x), np.asarray(y)
        if ax.shape != ay.shape:
            d.note(f"{where}: shape {ax.shape} vs {ay.shape}")
            return
        if ax.dtype.kind in "fiu" and ay.dtype.kind in "fiu":
            fx, fy = ax.astype(float).ravel(), ay.astype(float).ravel()
            both_nan = np.isnan(fx) & np.isnan(fy)
            err = np.abs(fx - fy)
            err[both_nan] = 0.0
            scale = np.maximum(np.abs(fx), np.abs(fy))
            bad = ~(err <= d.atol + d.rtol * scale) & ~both_nan
            d.values += fx.size
            with np.errstate(invalid="ignore", divide="ignore"):
                rel = np.where(scale > 0, err / scale, 0.0)
            rel[(err <= d.atol) | both_nan] = 0.0
            if rel.size:
                d.worst = max(d.worst, float(np.nanmax(rel)))
            if bad.any():
                i = int(np.argmax(bad))
                d.note(f"{where}: {int(bad.sum())} of {fx.size} values differ (first at {i}: "
                       f"{fx[i]!r} vs {fy[i]!r})")
        elif ax.dtype.kind in "SOU" or ay.dtype.kind in "SOU":
            sx = [v.decode() if isinstance(v, bytes) else str(v) for v in ax.ravel()]
            sy = [v.decode() if isinstance(v, bytes) else str(v) for v in ay.ravel()]
            compare_lines(where, [rename_words(s, renames) for s in sx], sy, d)
        elif not np.array_equal(ax, ay):
            d.note(f"{where}: values differ")

    with h5py.File(a_path, "r") as fa, h5py.File(b_path, "r") as fb:
        ia = {renamed_path(k, renames): v for k, v in collect(fa).items()}
        ib = collect(fb)
        for name in sorted(set(ia) | set(ib)):
            if name not in ia or name not in ib:
                d.note(f"{path}:/{name}: only in {'candidate' if name in ib else 'reference'}")
                continue
            oa, ob = ia[name], ib[name]
            if isinstance(oa, h5py.Dataset) and isinstance(ob, h5py.Dataset):
                same_value(f"{path}:/{name}", oa[()], ob[()])
            aa, ab = attrs(oa), attrs(ob)
            aa = {renames.get(f"{name}@{k}", renamed(k, renames)): v for k, v in aa.items()}
            for k in sorted(set(aa) | set(ab)):
                if k not in aa or k not in ab:
                    d.note(f"{path}:/{name}@{k}: only in {'candidate' if k in ab else 'reference'}")
                else:
                    same_value(f"{path}:/{name}@{k}", aa[k], ab[k])
        ra, rb = {renamed(k, renames): v for k, v in attrs(fa).items()}, attrs(fb)
        for k in sorted(set(ra) | set(rb)):
            if k in ra and k in rb:
                same_value(f"{path}:@{k}", ra[k], rb[k])
            else:
                d.note(f"{path}:@{k}: only in {'candidate' if k in rb else 'reference'}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("reference", help="result tree to compare against (e.g. the outputs before a change)")
    ap.add_argument("candidate", help="result tree to check")
    ap.add_argument("--rtol", type=float, default=1e-9, help="relative tolerance (default 1e-9)")
    ap.add_argument("--atol", type=float, default=1e-300, help="absolute tolerance (default 1e-300)")
    ap.add_argument("--renames", help="JSON file {old: new} of intended output-name changes")
    ap.add_argument("--same-path", action="append", default=[], metavar="REF=CAND",
                    help="a path prefix of the reference that names the same place as the candidate's "
                         "(repeatable; e.g. the two source trees)")
    ap.add_argument("--quiet", action="store_true", help="print only the summary")
    args = ap.parse_args()
    for p in (args.reference, args.candidate):
        if not os.path.isdir(p):
            print(f"compare_results: '{p}' is not a directory", file=sys.stderr)
            return 2
    renames = json.load(open(args.renames)) if args.renames else {}
    for alias in args.same_path:
        if "=" not in alias:
            print(f"compare_results: --same-path '{alias}' is not REF=CAND", file=sys.stderr)
            return 2
        PATH_ALIASES.append(tuple(alias.split("=", 1)))
    d = Diff(args.rtol, args.atol)
    handlers = {".csv": compare_csv, ".json": compare_json, ".jsonl": compare_json, ".h5": compare_h5,
                ".txt": compare_text, ".md": compare_text, ".log": compare_text, ".toml": compare_text}
    files = 0
    for base, _, names in os.walk(args.reference):
        for n in sorted(names):
            a = os.path.join(base, n)
            rel = os.path.relpath(a, args.reference)
            b = os.path.join(args.candidate, rel)
            if not os.path.exists(b):
                d.note(f"{rel}: missing in candidate")
                continue
            files += 1
            ext = os.path.splitext(n)[1]
            if "timing" in n:  # run times of the steps, not results
                continue
            if ext in handlers:
                try:
                    handlers[ext](rel, a, b, d, renames)
                except Exception as e:  # a file that cannot be read is a difference, not a crash
                    d.note(f"{rel}: cannot compare ({e})")
    for base, _, names in os.walk(args.candidate):
        for n in names:
            rel = os.path.relpath(os.path.join(base, n), args.candidate)
            if not os.path.exists(os.path.join(args.reference, rel)):
                d.note(f"{rel}: only in candidate")
    if not args.quiet:
        for p in d.problems:
            print(p)
    print(f"compare_results: {files} files, {d.values} values, largest relative difference "
          f"{d.worst:.3g}, {len(d.problems)} differences (rtol {args.rtol:g}; "
          f"{d.passages} of them changed passages of text)")
    return 0 if not d.problems else 1


if __name__ == "__main__":
    sys.exit(main())
